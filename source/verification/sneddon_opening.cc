#include <hfpd/coupling/fracture_zone_cluster.h>
#include <hfpd/errors.h>
#include <hfpd/verification/sneddon_opening.h>

#include <cmath>
#include <iomanip>
#include <map>
#include <sstream>

namespace hfpd
{
  double
  sneddon_half_opening(const double x,
                       const double p,
                       const double l_c,
                       const double E,
                       const double nu)
  {
    const double E_prime = E / (1 - nu * nu);
    const double r       = x / l_c;
    return r * r >= 1 ? 0. : 2 * p * l_c / E_prime * std::sqrt(1 - r * r);
  }

  double
  griffith_pressure(const double E,
                    const double nu,
                    const double Gc,
                    const double l_c)
  {
    return std::sqrt(E / (1 - nu * nu) * Gc / (numbers::PI * l_c));
  }

  template <int dim>
  SneddonOpening<dim>::SneddonOpening(const Scene<dim> &scene,
                                      const Parameters &prm)
    : scene(scene)
    , prm(prm)
  {
    if (prm.scene.kind != "pressure driven")
      throw InputError("entry 'Verification/Exact solution' = 'sneddon' "
                       "needs 'Scene/Kind' = pressure driven.");
    if (scene.initial_cracks.empty())
      throw InputError("entry 'Verification/Exact solution' = 'sneddon' "
                       "needs an initial crack ('Cracks/Initial cracks' is "
                       "empty).");
    crack = scene.initial_cracks.front();
    if (std::abs(crack.a[1] - crack.b[1]) > 1e-12 * crack.length())
      throw InputError("entry 'Verification/Exact solution' = 'sneddon': the "
                       "first initial crack must be horizontal (y1 = y2).");
    l_c = 0.5 * crack.length();
    // A dry crack under remote stress is compared at that stress.
    remote    = scene.remote_stress != nullptr;
    load_name = remote ? "sigma" : "p";
    x_c       = 0.5 * (crack.a[0] + crack.b[0]);
    y_c       = crack.a[1];
    // The node rows just above and below the crack line.
    const double y0 = scene.lower_left[1], dx = scene.dx;
    const double k = (y_c - y0) / dx;
    if (std::abs(k - std::round(k)) < 1e-6)
      throw InputError("entry 'Cracks/Initial cracks': for 'sneddon' the "
                       "crack must lie between node rows, not on one (y = " +
                       std::to_string(y_c) + ").");
    y_below = y0 + std::floor(k) * dx;
    y_above = y_below + dx;
    for (const double t : prm.verification.check_times)
      if (t > prm.time.end_time)
        throw InputError("entry 'Verification/Check times': " +
                         std::to_string(t) + " lies after 'Time/End time'.");
  }

  template <int dim>
  void
  SneddonOpening<dim>::record_opening(const PeridynamicSolid<dim> &solid,
                                      const std::vector<double>   &u,
                                      const double                 time,
                                      const double                 p,
                                      const double                 s_c,
                                      CsvFile                     &csv)
  {
    // (x, z) -> u_y on the row above and below; gathered on every rank.
    std::vector<double> local; // x, +1/-1, u_y
    const double        tol = 1e-6 * scene.dx;
    const double        z_mid =
      dim == 3 ?
               0.5 * (scene.lower_left[dim - 1] + scene.upper_right[dim - 1]) :
               0.;
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      {
        const auto &x = solid.position[i];
        if (x[0] < crack.a[0] - tol || x[0] > crack.b[0] + tol)
          continue;
        if (dim == 3 && std::abs(x[dim - 1] - z_mid) > 0.5 * scene.dx)
          continue;
        const bool above = std::abs(x[1] - y_above) < tol;
        const bool below = std::abs(x[1] - y_below) < tol;
        if (above || below)
          local.insert(local.end(), {x[0], above ? 1. : -1., u[dim * i + 1]});
      }
    const auto all = Utilities::MPI::all_gather(solid.communicator(), local);
    std::map<long, std::pair<double, double>> rows; // x index -> (up, down)
    for (const auto &part : all)
      for (std::size_t k = 0; k < part.size(); k += 3)
        {
          const long key = std::lround(part[k] / scene.dx);
          (part[k + 1] > 0 ? rows[key].first : rows[key].second) = part[k + 2];
        }
    const double E       = prm.material.youngs_modulus,
                 nu      = prm.material.poissons_ratio;
    const auto   largest = solid.largest_intact_stretch(u);
    const double s_max   = largest.stretch;
    // Under remote stress the two node rows also move apart by the
    // uncracked body's strain eps_yy (y_above - y_below); the crack's own
    // opening, which Sneddon's solution describes, is what remains.
    // eps_yy = (1 - nu^2) sigma/E in plane strain with sigma_xx = 0, sigma/E
    // in 3D uniaxial stress.
    const double uniform = remote ? 0.5 * (dim == 2 ? 1 - nu * nu : 1.) * p /
                                      E * (y_above - y_below) :
                                    0.;
    Check        check{time,
                p,
                0.,
                0.,
                sneddon_half_opening(0, p, l_c, E, nu),
                s_c,
                s_max,
                s_max > 0 ? p * s_c / s_max : 0.,
                largest.from,
                largest.to};
    // Once bonds have broken the response is no longer linear in the load.
    if (initiation_time >= 0)
      check.first_break_estimate = 0;
    else
      csv.row("first_break_estimate",
              centre_row(
                time,
                check.first_break_estimate,
                griffith_pressure(E, nu, prm.material.fracture_energy, l_c)));
    double     best_centre = 1e300;
    const auto row         = [&](const char  *quantity,
                         const double x,
                         const double computed,
                         const double reference) {
      csv.row(quantity,
              dim == 2 ? std::vector<double>{x,
                                             y_c,
                                             time,
                                             computed,
                                             reference,
                                             std::abs(computed - reference)} :
                                 std::vector<double>{x,
                                             y_c,
                                             z_mid,
                                             time,
                                             computed,
                                             reference,
                                             std::abs(computed - reference)});
    };
    for (const auto &[key, ud] : rows)
      {
        const double x         = key * scene.dx;
        const double computed  = 0.5 * (ud.first - ud.second) - uniform;
        const double reference = sneddon_half_opening(x - x_c, p, l_c, E, nu);
        row("half_opening", x, computed, reference);
        // The check's own measure, |u/u_S - 1| where Sneddon's opening is
        // not near zero: the quantity a study of the opening compares.
        if (std::abs(x - x_c) <= 0.8 * l_c + 1e-9)
          {
            row("half_opening/sneddon", x, computed / reference, 1.);
            check.max_relative_error =
              std::max(check.max_relative_error,
                       std::abs(computed / reference - 1));
          }
        if (std::abs(x - x_c) < best_centre)
          {
            best_centre          = std::abs(x - x_c);
            check.centre_opening = computed;
          }
      }
    checks.push_back(check);
  }

  template <int dim>
  double
  SneddonOpening<dim>::load(const double t) const
  {
    return (remote ? scene.remote_stress : scene.crack_pressure)
      ->value(Point<1>(t));
  }

  template <int dim>
  std::vector<double>
  SneddonOpening<dim>::centre_row(const double time,
                                  const double computed,
                                  const double reference) const
  {
    std::vector<double> row = {x_c, y_c};
    if (dim == 3)
      row.push_back(0.5 *
                    (scene.lower_left[dim - 1] + scene.upper_right[dim - 1]));
    row.insert(row.end(),
               {time, computed, reference, std::abs(computed - reference)});
    return row;
  }

  template <int dim>
  void
  SneddonOpening<dim>::record_initiation(const double time,
                                         const double p,
                                         const double dp,
                                         CsvFile     &csv)
  {
    if (initiation_time >= 0)
      return;
    initiation_time        = time;
    initiation_pressure    = p;
    initiation_resolution  = dp;
    const double reference = 59.235e6; // the paper's, Sect. 4.3
    csv.row("initiation_pressure", centre_row(time, p, reference));
  }

  template <int dim>
  void
  SneddonOpening<dim>::record_propagation(const double time,
                                          const double p,
                                          CsvFile     &csv)
  {
    if (propagation_time >= 0)
      return;
    propagation_time     = time;
    propagation_pressure = p;
    const double E       = prm.material.youngs_modulus,
                 nu      = prm.material.poissons_ratio;
    const double reference =
      griffith_pressure(E, nu, prm.material.fracture_energy, l_c);
    csv.row("propagation_pressure", centre_row(time, p, reference));
  }

  template <int dim>
  void
  SneddonOpening<dim>::setup(const SceneFields<dim> &f)
  {
    fields = &f;
    notch  = FractureZoneCluster<dim>::x_extent(f.tria, f.coupling, scene.dx);
    for (const auto &c : scene.initial_cracks)
      {
        notch.first  = std::min({notch.first, c.a[0], c.b[0]});
        notch.second = std::max({notch.second, c.a[0], c.b[0]});
      }
  }

  template <int dim>
  std::vector<double>
  SneddonOpening<dim>::stop_times() const
  {
    return prm.verification.check_times;
  }

  template <int dim>
  void
  SneddonOpening<dim>::after_step(const TimeGrid        &time,
                                  const double           dt,
                                  const StepResult<dim> &result,
                                  CsvFile               &csv)
  {
    const double t = time.current();
    if (result.bonds_broken > 0)
      record_initiation(t, load(t), load(t) - load(t - dt), csv);
    if (time.is_at_any(prm.verification.check_times))
      record_opening(*fields->solid,
                     fields->quasi_static->displacement(),
                     t,
                     load(t),
                     fields->quasi_static->critical_stretch(),
                     csv);
    const auto extent = FractureZoneCluster<dim>::x_extent(fields->tria,
                                                           fields->coupling,
                                                           scene.dx);
    if (extent.first < notch.first - 0.5 * scene.dx ||
        extent.second > notch.second + 0.5 * scene.dx)
      record_propagation(t, load(t), csv);
    // The tips at the end of the run, for the symmetry check.
    tip_min = extent.first;
    tip_max = extent.second;
  }

  template <int dim>
  void
  SneddonOpening<dim>::print_summary(ConditionalOStream &out) const
  {
    const double E    = prm.material.youngs_modulus,
                 nu   = prm.material.poissons_ratio;
    const auto in_mpa = [](const double v) {
      std::ostringstream s;
      s << std::fixed << std::setprecision(3) << v / 1e6;
      return s.str();
    };
    out << "Verification: Sneddon opening and crack initiation (paper Ex. 3), "
        << "dx = " << scene.dx << " m, delta = " << scene.horizon
        << " m, l_c = " << l_c << " m"
        << (remote ? ", dry crack under the remote stress sigma" : "")
        << std::endl;
    for (const auto &c : checks)
      out << "  " << load_name << " = " << std::fixed << std::setprecision(3)
          << c.pressure / 1e6 << " MPa (t = " << std::setprecision(3) << c.time
          << " s): centre half opening " << std::scientific
          << std::setprecision(4) << c.centre_opening << " m, Sneddon "
          << c.centre_reference
          << " m; max |u/u_S - 1| at |x| <= 0.8 l_c = " << std::fixed
          << std::setprecision(4) << c.max_relative_error
          << " (target <= " << prm.verification.tolerance << "): "
          << (c.max_relative_error <= prm.verification.tolerance ? "met" :
                                                                   "NOT met")
          << std::endl
          << "    largest intact-bond stretch " << std::scientific
          << std::setprecision(4) << c.largest_stretch << ", bond ("
          << std::fixed << std::setprecision(4) << c.largest_stretch_from
          << ")-(" << c.largest_stretch_to << "); s_c = " << std::scientific
          << c.s_c << ": "
          << (c.first_break_estimate > 0 ?
                "with the load proportional to " + load_name +
                  " the first bond breaks at " +
                  in_mpa(c.first_break_estimate) + " MPa" :
                std::string(
                  "bonds have broken by then: no first-break estimate"))
          << std::endl;
    const double griffith =
      griffith_pressure(E, nu, prm.material.fracture_energy, l_c);
    if (initiation_time >= 0)
      out << "  initiation: " << load_name << " = " << std::fixed
          << std::setprecision(3) << initiation_pressure / 1e6
          << " MPa (resolution " << initiation_resolution / 1e6
          << " MPa) at t = " << std::setprecision(2) << initiation_time
          << " s; paper 59.235 MPa, Griffith " << std::setprecision(2)
          << griffith / 1e6 << " MPa" << std::endl;
    else
      out << "  initiation: no bond breaks up to the end time (Griffith "
          << std::fixed << std::setprecision(2) << griffith / 1e6 << " MPa)"
          << std::endl;
    if (propagation_time >= 0)
      out << "  propagation (fracture zone beyond the notch): " << load_name
          << " = " << std::setprecision(3) << propagation_pressure / 1e6
          << " MPa at t = " << std::setprecision(2) << propagation_time
          << " s; Griffith " << griffith / 1e6 << " MPa" << std::endl;
    else if (initiation_time >= 0)
      out << "  propagation: the fracture zone stays on the notch up to the "
             "end time"
          << std::endl;
    if (initiation_time >= 0)
      {
        const double left = x_c - tip_min, right = tip_max - x_c;
        out << "  final tips: x = " << std::setprecision(4) << tip_min
            << " and " << tip_max
            << " m; |right - left|/dx = " << std::setprecision(2)
            << std::abs(right - left) / scene.dx << " (target <= 2): "
            << (std::abs(right - left) <= 2 * scene.dx + 1e-9 ? "met" :
                                                                "NOT met")
            << std::endl;
      }
    out.get_stream().unsetf(std::ios_base::floatfield);
  }

  template <int dim>
  void
  SneddonOpening<dim>::serialize(Checkpoint<dim> &checkpoint)
  {
    checkpoint.records("check/Sneddon checks", checks);
    checkpoint.value("check/initiation time", initiation_time);
    checkpoint.value("check/initiation pressure", initiation_pressure);
    checkpoint.value("check/initiation resolution", initiation_resolution);
    checkpoint.value("check/propagation time", propagation_time);
    checkpoint.value("check/propagation pressure", propagation_pressure);
    checkpoint.value("check/tip min", tip_min);
    checkpoint.value("check/tip max", tip_max);
  }

  template class SneddonOpening<2>;
  template class SneddonOpening<3>;

  HFPD_REGISTER_EXACT_SOLUTION_CHECK(
    SneddonOpening,
    2,
    "sneddon",
    "paper Ex. 3, the half opening along the first initial crack against "
    "Eq. 4.5, and the load at initiation against Griffith's.")
} // namespace hfpd
