// Which bonds a crack segment cuts: crossing bonds, bonds that miss the
// segment's ends, bonds parallel to it, and the half-open rule for a node
// exactly on the crack's line (it counts as lying on the left side, so a
// bond from it to the right side is cut and one to the left side is not).
#include <hfpd/line_segment.h>

#include "../tests.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                           &log = initlog();
  using P                                      = dealii::Point<2>;
  const hfpd::LineSegment crack{P(0, 0), P(1, 0)}; // left side is y > 0
  const struct
  {
    const char *what;
    P           p, q;
    bool        expected;
  } cases[] = {
    {"crossing in the middle", P(0.5, -0.1), P(0.5, 0.1), true},
    {"crossing obliquely", P(0.2, -0.1), P(0.4, 0.1), true},
    {"passing beyond the end", P(1.1, -0.1), P(1.1, 0.1), false},
    {"passing before the start", P(-0.1, -0.1), P(-0.05, 0.1), false},
    {"through the crack tip", P(1, -0.1), P(1, 0.1), true},
    {"parallel, above", P(0.2, 0.1), P(0.8, 0.1), false},
    {"on the line to below", P(0.5, 0), P(0.5, -0.1), true},
    {"on the line to above", P(0.5, 0), P(0.5, 0.1), false},
    {"along the line", P(0.2, 0), P(0.4, 0), false},
    {"both on one side", P(0.2, 0.1), P(0.4, 0.3), false},
  };
  unsigned int wrong = 0;
  for (const auto &c : cases)
    {
      const bool cut = crack.cuts(c.p, c.q);
      // The rule must not depend on the bond's direction.
      const bool symmetric = crack.cuts(c.q, c.p) == cut;
      wrong += (cut != c.expected || !symmetric);
      log << c.what << ": " << (cut ? "cut" : "not cut")
          << (cut == c.expected && symmetric ? "" : "  WRONG") << std::endl;
    }
  log << wrong << " wrong" << std::endl;
}
