// The Q1 element matrices of one square element of side h against hand
// values: mass M = h^2/36 [4 2 2 1; ...] and stiffness K = 1/6 [4 -1 -1 -2;
// ...] in deal.II's lexicographic vertex order (0,0), (h,0), (0,h), (h,h).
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
  FullMatrix<double> mass, stiffness;
  hfpd::q1_element_matrices<2>(dofs.begin_active(), mass, stiffness);

  // Hand values: the distance in the lexicographic order decides the entry.
  const double m_hand[4][4] = {{4, 2, 2, 1},
                               {2, 4, 1, 2},
                               {2, 1, 4, 2},
                               {1, 2, 2, 4}};
  const double k_hand[4][4] = {{4, -1, -1, -2},
                               {-1, 4, -2, -1},
                               {-1, -2, 4, -1},
                               {-2, -1, -1, 4}};
  double       m_error = 0, k_error = 0;
  log << "36 M/h^2 and 6 K:" << std::endl;
  for (unsigned int i = 0; i < 4; ++i)
    {
      for (unsigned int j = 0; j < 4; ++j)
        {
          log << std::setw(4) << std::round(36 * mass(i, j) / (h * h)) << " ";
          m_error =
            std::max(m_error,
                     std::abs(36 * mass(i, j) / (h * h) - m_hand[i][j]));
          k_error =
            std::max(k_error, std::abs(6 * stiffness(i, j) - k_hand[i][j]));
        }
      log << "  |";
      for (unsigned int j = 0; j < 4; ++j)
        log << std::setw(4) << std::round(6 * stiffness(i, j)) << " ";
      log << std::endl;
    }
  log << "max deviation from hand values: mass "
      << (m_error < 1e-12 ? "< 1e-12" : "LARGE") << ", stiffness "
      << (k_error < 1e-12 ? "< 1e-12" : "LARGE") << std::endl;
}
