// hfpd: the command-line driver.
//
//   hfpd scene.prm                 run a scene (mpirun -np N hfpd scene.prm)
//   hfpd scene.prm --set "Geometry/Grid spacing dx = 0.005" ...
//                                  the same with entries replaced
//   hfpd scene.prm --resume        continue from the output folder's
//                                  checkpoint
//   hfpd --print-parameters        every entry with documentation, default
//                                  and allowed values
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>

#include <hfpd/errors.h>
#include <hfpd/hydraulic_fracture_problem.h>
#include <hfpd/parameters.h>
#include <hfpd/plugin_registry.h>
#include <hfpd/stop_request.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace
{
  void
  print_usage()
  {
    std::cout
      << "Usage: hfpd SCENE.prm [--set \"Subsection/Entry = value\"]... "
         "[--resume]\n"
         "                               run a scene\n"
         "       hfpd --print-parameters print every entry with its "
         "documentation, default and allowed values\n"
         "       hfpd --help             this text\n"
         "\n--set replaces one entry of SCENE.prm after the file is read, "
         "e.g.\n"
         "  hfpd SCENE.prm --set \"Geometry/Grid spacing dx = 0.005\" "
         "--set \"Time/Time step = 2e-3\"\n"
         "(repeatable, applied in order; the path names the subsections, "
         "nested ones\n"
         "as 'Flow boundary conditions/Left/Value'). Each is checked like "
         "an entry of\n"
         "the file: an unknown name or a bad value stops before any output "
         "(exit 2),\n"
         "and used_parameters.prm records the value that ran.\n"
         "\n--resume continues from the checkpoint in the scene's output "
         "folder ('Output/\n"
         "Checkpoint interval'; SIGINT and SIGTERM write one too), on any "
         "number of ranks,\n"
         "appending to the CSV files; without a checkpoint it starts at t = "
         "0. Only\n"
         "'Time/End time', 'Scene/Output directory' and Output entries that "
         "do not change\n"
         "the results may differ from the run that wrote it.\n"
         "\nScene kinds ('Scene/Kind'):\n"
      << hfpd::registered_descriptions("scene kind")
      << "\nExact solutions ('Verification/Exact solution'):\n"
      << hfpd::registered_descriptions("exact solution")
      << "\nPermeability laws ('Fracture flow/Permeability law'):\n"
      << hfpd::registered_descriptions("permeability law");
  }
} // namespace

int
main(int argc, char **argv)
{
  using namespace dealii;
  // Started without mpirun, Open MPI's singleton start launches a helper
  // daemon first, which costs 0.3-0.5 s of every run (a bare MPI_Init and
  // MPI_Finalize: 0.8 s against 0.4 s isolated, measured here), a fifth of
  // Ex. 1. hfpd never spawns processes, so an isolated singleton is all it
  // needs. An explicit setting is kept; other MPI libraries ignore it.
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK"))
    setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  const bool root = Utilities::MPI::this_mpi_process(comm) == 0;

  // One scene or option and any number of --set overrides, in any order.
  std::string              argument;
  std::vector<std::string> overrides;
  bool                     command_line_ok = true;
  bool                     resume          = false;
  for (int i = 1; i < argc; ++i)
    {
      const std::string word = argv[i];
      if (word == "--resume")
        resume = true;
      else if (word == "--set" && i + 1 < argc)
        overrides.emplace_back(argv[++i]);
      else if (word.rfind("--set=", 0) == 0)
        overrides.emplace_back(word.substr(6));
      else if (word.rfind("--", 0) == 0 && word != "--help" &&
               word != "--print-parameters")
        command_line_ok = false; // an unknown option, not a scene
      else if (argument.empty())
        argument = word;
      else
        command_line_ok = false;
    }
  if (argument == "--help" || argument == "-h")
    {
      if (root)
        print_usage();
      return 0;
    }
  if (!command_line_ok || argument.empty() ||
      (argument == "--print-parameters" && (!overrides.empty() || resume)))
    {
      if (root)
        print_usage();
      return 1;
    }

  ParameterHandler prm_handler;
  try
    {
      hfpd::Parameters prm;
      if (argument == "--print-parameters")
        {
          prm.add_parameters(prm_handler);
          if (root)
            hfpd::Parameters::print_documented(prm_handler, std::cout);
          return 0;
        }
      prm.read(prm_handler, argument, overrides);
      hfpd::StopRequest::install();
      return prm.dimension == 2 ?
               hfpd::run_scene<2>(prm, prm_handler, comm, resume) :
               hfpd::run_scene<3>(prm, prm_handler, comm, resume);
    }
  catch (const hfpd::InputError &e)
    {
      if (root)
        std::cerr << "hfpd: input error: " << e.what() << std::endl;
      return 2;
    }
  catch (const hfpd::NumericalError &e)
    {
      if (root)
        std::cerr << "hfpd: numerical error: " << e.what() << std::endl;
      return 3;
    }
  catch (const std::exception &e)
    {
      // Thrown on some ranks only, it would leave the others waiting in
      // their next collective call for ever: stop them all.
      std::cerr << "hfpd: unexpected error on rank "
                << Utilities::MPI::this_mpi_process(comm) << ": " << e.what()
                << std::endl;
      if (Utilities::MPI::n_mpi_processes(comm) > 1)
        MPI_Abort(comm, 4);
      return 4;
    }
}
