// The Q1 coupling element matrix C(i, 2j + d) = int N_i dN_j/dx_d of one
// square element of side h (the transpose of the paper's Q, Eq. 3.1.2, with
// alpha = 1) against hand values: 12 C/h = s_j (2 if vertices i and j share
// the other coordinate, else 1), s_j = -1 or +1 as vertex j lies at the low
// or high end of direction d. Then two consequences: a translation takes up
// no volume (rows sum to 0), and u = (x, 0) gives int N_i div u = h^2/4.
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>

#include <hfpd/flow/q1_element_matrices.h>

#include "../tests.h"

using namespace dealii;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log = initlog();
  const double                     h   = 0.5;
  Triangulation<2>                 tria;
  GridGenerator::hyper_rectangle(tria, Point<2>(1, 2), Point<2>(1 + h, 2 + h));
  FE_Q<2>       fe(1);
  DoFHandler<2> dofs(tria);
  dofs.distribute_dofs(fe);
  FullMatrix<double> C;
  hfpd::q1_coupling_element_matrix<2>(dofs.begin_active(), C);

  // Vertex v of deal.II's lexicographic order sits at (v % 2, v / 2) h.
  const auto at_high = [](const unsigned int v, const unsigned int d) {
    return d == 0 ? v % 2 : v / 2;
  };
  double error = 0;
  log << "12 C/h (rows i; columns j = 0..3, d = x then y):" << std::endl;
  for (unsigned int i = 0; i < 4; ++i)
    {
      for (unsigned int d = 0; d < 2; ++d)
        for (unsigned int j = 0; j < 4; ++j)
          {
            const double s = at_high(j, d) ? 1. : -1.;
            const double hand =
              s * (at_high(i, 1 - d) == at_high(j, 1 - d) ? 2 : 1);
            const double value = 12 * C(i, 2 * j + d) / h;
            error              = std::max(error, std::abs(value - hand));
            log << std::setw(4) << std::round(value)
                << (j == 3 && d == 0 ? "  |" : "");
          }
      log << std::endl;
    }
  log << "max deviation from hand values: "
      << (error < 1e-12 ? "< 1e-12" : "LARGE") << std::endl;

  double translation = 0, stretch_error = 0;
  for (unsigned int i = 0; i < 4; ++i)
    {
      double t = 0, s = 0;
      for (unsigned int j = 0; j < 4; ++j)
        {
          t += C(i, 2 * j) + C(i, 2 * j + 1);
          s += C(i, 2 * j) * (1 + h * at_high(j, 0)); // u_x = x at vertex j
        }
      translation   = std::max(translation, std::abs(t));
      stretch_error = std::max(stretch_error, std::abs(s / (h * h / 4) - 1));
    }
  log << "translation: max |sum_j C u_j| = "
      << (translation < 1e-12 ? "< 1e-12" : "LARGE")
      << "; u = (x, 0): max |(C u)_i/(h^2/4) - 1| = "
      << (stretch_error < 1e-12 ? "< 1e-12" : "LARGE") << std::endl;
}
