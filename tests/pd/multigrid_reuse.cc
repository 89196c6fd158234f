// 'Solid/Multigrid reuse': a notched plate pulled apart step by step, whose
// crack grows in cascades of several breaking rounds, solved with a
// multigrid set up after every round and with one kept: over the rounds of
// a step, and while it is fast (at the default iteration factor 2, and at
// 1, which rejects kept hierarchies more often and so takes the path that
// sets one up and solves again). A kept hierarchy must not change the
// result beyond the solver tolerance (the same bonds break in every step;
// the displacement agrees to 1e-8 relative at |r| <= 1e-11 |r_0|) and must
// save set-ups. Reuse with the assembled tangent is refused. The set-up
// counts with reuse and the CG counts depend on the partition and the
// round-off, and are not printed.
#include <deal.II/base/mpi.h>

#include <hfpd/errors.h>
#include <hfpd/peridynamics/quasi_static_solver.h>

#include "../pd_setup.h"

using namespace dealii;

namespace
{
  std::string
  plate(const std::string &solid)
  {
    return "subsection Geometry\n set Lower left corner = 0, 0\n"
           " set Upper right corner = 0.4, 0.4\n set Grid spacing dx = "
           "0.01\nend\n"
           "subsection Cracks\n set Initial cracks = 0, 0.205 : 0.1, 0.205\n"
           "end\n"
           "subsection Material\n set Young's modulus E = 1e9\n"
           " set Poisson's ratio nu = 0.25\nend\n"
           "subsection Solid\n set Residual tolerance = 1e-11\n"
           " set Critical stretch s_c = 1e-3\n" +
           solid +
           "end\n"
           "subsection Solid boundary conditions\n"
           " subsection Bottom\n  set Type = fixed\n end\n"
           " subsection Top\n  set Type = displacement\n"
           "  set Value = 0; 2e-5*t\n end\nend\n";
  }

  struct Run
  {
    std::vector<types::global_dof_index> broken; // per step
    unsigned int                         rounds = 0, setups = 0;
    std::vector<double>                  u; // owned nodes' components
  };

  Run
  run(const std::string &solid, const unsigned int n_steps)
  {
    PdSetup<2>                 setup(plate(solid));
    hfpd::QuasiStaticSolver<2> qs(*setup.solid, setup.prm);
    Run                        result;
    for (unsigned int step = 1; step <= n_steps; ++step)
      {
        const auto report = qs.solve(step, step);
        result.broken.push_back(report.bonds_broken);
        result.rounds += report.solves;
        result.setups += report.multigrid_setups;
      }
    const auto &u = qs.displacement();
    result.u.assign(u.begin(), u.begin() + 2 * setup.solid->n_owned_nodes());
    return result;
  }

  // max |a - b| / max |b| over all ranks.
  double
  relative_difference(const std::vector<double> &a,
                      const std::vector<double> &b)
  {
    double d = 0, scale = 0;
    for (std::size_t k = 0; k < a.size(); ++k)
      {
        d     = std::max(d, std::abs(a[k] - b[k]));
        scale = std::max(scale, std::abs(b[k]));
      }
    return Utilities::MPI::max(d, MPI_COMM_WORLD) /
           Utilities::MPI::max(scale, MPI_COMM_WORLD);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ofstream                   &log     = initlog();
  const unsigned int               n_steps = 12;
  const Run                        rebuild =
    run(" set Multigrid reuse = rebuild every time\n", n_steps);
  types::global_dof_index total   = 0;
  unsigned int            growing = 0;
  for (const auto b : rebuild.broken)
    {
      total += b;
      growing += (b > 0);
    }
  log << "rebuild every time: " << n_steps << " steps, " << growing
      << " of them break bonds (" << total << " in all) in " << rebuild.rounds
      << " solves; " << rebuild.setups << " multigrid set-ups" << std::endl;
  for (const auto &[policy, factor] :
       std::vector<std::pair<std::string, std::string>>{
         {"reuse within a step", "2"},
         {"reuse while fast", "2"},
         {"reuse while fast", "1"}})
    {
      const Run reuse =
        run(" set Multigrid reuse = " + policy +
              "\n set Multigrid reuse iteration factor = " + factor + "\n",
            n_steps);
      const double d = relative_difference(reuse.u, rebuild.u);
      log << policy << ", factor " << factor
          << ": the same bonds break in every step: "
          << (reuse.broken == rebuild.broken ? "yes" : "NO")
          << "; max |u - u_rebuild|/max |u_rebuild| "
          << (d <= 1e-8 ? "<= 1e-8" : "> 1e-8: NOT met") << "; fewer set-ups: "
          << (reuse.setups < rebuild.setups ? "yes" : "NO") << std::endl;
    }
  try
    {
      run(" set Multigrid reuse = reuse while fast\n"
          " set Newton operator = assembled\n",
          1);
      log << "reuse with the assembled tangent: accepted (NOT expected)"
          << std::endl;
    }
  catch (const hfpd::InputError &)
    {
      log << "reuse with the assembled tangent: refused (InputError)"
          << std::endl;
    }
}
