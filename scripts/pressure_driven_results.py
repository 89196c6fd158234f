"""What the Ex. 3 scripts read from a pressure-driven run's statistics.csv."""
import csv
import os


def notch_exit_pressure(statistics_csv, dx, l_c=0.05):
    """Crack pressure of the first step with a fracture cell beyond the
    notch ends x = +-l_c, or None (also when the file is missing)."""
    if not os.path.exists(statistics_csv):
        return None
    for r in csv.DictReader(open(statistics_csv)):
        lo, hi = float(r["fracture_zone_x_min"]), float(r["fracture_zone_x_max"])
        if hi > l_c + 0.5 * dx or lo < -l_c - 0.5 * dx:
            return float(r["crack_pressure"])
    return None
