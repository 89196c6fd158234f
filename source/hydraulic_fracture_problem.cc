// @sect3{The hfpd scene driver}
//
// This file is the "step program" of hfpd. A run goes through the same
// stages as a deal.II tutorial: build the mesh from the scene, distribute
// the Q1 degrees of freedom, create the PD nodes on the vertices, map their
// damage to element properties, then march in time and write results.
//
// Everything that can be wrong with the input is checked in the constructor
// and in setup(), before the output folder is created, so that a bad .prm
// file leaves no half-written results behind.

#include <deal.II/base/utilities.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/particles/data_out.h>

#include <hfpd/coupling/crack_aperture.h>
#include <hfpd/coupling/fracture_zone_cluster.h>
#include <hfpd/hydraulic_fracture_problem.h>
#include <hfpd/verification/single_crack_diffusion.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <sys/resource.h>

namespace hfpd
{
  double
  peak_memory_over_ranks(const MPI_Comm comm)
  {
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    return Utilities::MPI::sum(usage.ru_maxrss * 1024., comm);
  }

  // @sect4{Construction: the scene is validated here}
  template <int dim>
  HydraulicFractureProblem<dim>::HydraulicFractureProblem(
    const Parameters       &prm,
    const ParameterHandler &prm_handler,
    const MPI_Comm          comm)
    : prm(prm)
    , prm_handler(prm_handler)
    , comm(comm)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(comm) == 0)
    // Each rank times itself (MPI_COMM_SELF); print_wall_time_statistics()
    // gathers min/avg/max over the ranks at the end. A timer on the world
    // communicator would print a warning whenever an input error unwinds.
    , timer(pcout, TimerOutput::never, TimerOutput::wall_times)
    , scene(prm)
    , tria(comm)
    , flow(scene, prm, tria)
    , coupling(prm)
    , output_dir(prm.scene.output_directory)
  {}

  // @sect4{Set-up: mesh, DoFs, PD nodes and families, element properties}
  //
  // A scene builds only what it needs: without cracks there is no damage,
  // so no PD nodes are created at all ("model only what a scene requires").
  template <int dim>
  void
  HydraulicFractureProblem<dim>::setup()
  {
    TimerOutput::Scope t(timer, "setup");
    scene.create_mesh(tria);
    flow.attach_timer(timer);
    flow.setup();
    const bool mechanics = prm.scene.kind != "flow only";
    if (scene.has_cracks() || mechanics)
      {
        solid = std::make_unique<PeridynamicSolid<dim>>(scene,
                                                        flow.dof_handler(),
                                                        comm);
        solid->setup(mechanics);
        node_damage.reinit(flow.dof_handler().locally_owned_dofs(),
                           flow.locally_relevant_dofs(),
                           comm);
        update_damage_field();
      }
    if (mechanics)
      {
        quasi_static = std::make_unique<QuasiStaticSolver<dim>>(*solid, prm);
        quasi_static->timer = &timer;
      }
    if (prm.scene.kind == "consolidation")
      consolidation = std::make_unique<MonolithicConsolidation<dim>>(
        flow, *quasi_static, prm);
    if (prm.scene.kind == "pressure driven" && prm.pressure_driven.two_way)
      staggered = std::make_unique<StaggeredHydraulicFracture<dim>>(
        flow, *quasi_static, prm);
    if (prm.scene.kind == "fluid driven")
      {
        staggered = std::make_unique<StaggeredHydraulicFracture<dim>>(
          flow, *quasi_static, prm);
        // The crack mouth: across the crack the injection point lies on
        // (the first initial crack; a horizontal crack if there is none).
        const Point<dim> &x0 = scene.sources.front().location;
        mouth_normal[1]      = 1;
        if (!scene.initial_cracks.empty())
          {
            const auto  &c = scene.initial_cracks.front();
            const double t = c.length();
            mouth_normal[0] = -(c.b[1] - c.a[1]) / t;
            mouth_normal[1] = (c.b[0] - c.a[0]) / t;
          }
        injection_point =
          std::make_unique<PointEvaluator<dim>>(flow.dof_handler(),
                                                std::vector<Point<dim>>{x0});
        mouth_points = std::make_unique<PointEvaluator<dim>>(
          flow.dof_handler(),
          std::vector<Point<dim>>{x0 - 0.5 * scene.dx * mouth_normal,
                                  x0 + 0.5 * scene.dx * mouth_normal});
      }
    if (solid && coupling.aperture_from_bonds())
      node_aperture.reinit(flow.dof_handler().locally_owned_dofs(),
                           flow.locally_relevant_dofs(),
                           comm);
    properties_changed =
      coupling.update(flow.dof_handler(),
                      solid ? &node_damage : nullptr,
                      node_aperture.size() ? &node_aperture : nullptr);

    probe_evaluator =
      std::make_unique<PointEvaluator<dim>>(flow.dof_handler(), scene.probes);
    for (const auto &line : scene.sample_lines)
      {
        std::vector<Point<dim>> points;
        for (unsigned int k = 0; k < line.n_points; ++k)
          points.push_back(line.start + (line.end - line.start) *
                                          (double(k) / (line.n_points - 1)));
        line_evaluators.push_back(
          std::make_unique<PointEvaluator<dim>>(flow.dof_handler(), points));
      }
    prepare_verification();
  }

  template <int dim>
  void
  HydraulicFractureProblem<dim>::update_damage_field()
  {
    TrilinosWrappers::MPI::Vector owned(flow.dof_handler().locally_owned_dofs(),
                                        comm);
    solid->copy_damage_to(owned);
    owned.compress(VectorOperation::insert);
    node_damage = owned;
  }

  template <int dim>
  void
  HydraulicFractureProblem<dim>::update_properties(const bool bonds_broke)
  {
    TimerOutput::Scope t(timer, "coupling (damage to properties)");
    if (bonds_broke)
      update_damage_field();
    if (coupling.aperture_from_bonds())
      {
        TrilinosWrappers::MPI::Vector owned(
          flow.dof_handler().locally_owned_dofs(), comm);
        compute_node_apertures(*solid,
                               quasi_static->displacement(),
                               quasi_static->critical_stretch(),
                               owned);
        owned.compress(VectorOperation::insert);
        node_aperture = owned;
      }
    else if (!bonds_broke)
      {
        properties_changed = false;
        return;
      }
    properties_changed =
      coupling.update(flow.dof_handler(),
                      &node_damage,
                      node_aperture.size() ? &node_aperture : nullptr);
  }

  // @sect4{Verification set-up (paper Ex. 2)}
  //
  // The pressure diffuses along the first initial crack with
  // D = k_f/(mu_w s_f) = K_w k_f/mu_w; T_d = D t/L^2 fixes the times at
  // which the profile is compared with Eq. 4.3. The time loop lands on
  // these times exactly.
  template <int dim>
  void
  HydraulicFractureProblem<dim>::prepare_verification()
  {
    if (prm.verification.exact_solution == "none")
      return;
    if (prm.verification.exact_solution == "sneddon")
      {
        if (prm.scene.kind != "pressure driven")
          throw InputError("entry 'Verification/Exact solution' = 'sneddon' "
                           "needs 'Scene/Kind' = pressure driven.");
        sneddon = std::make_unique<SneddonOpening<dim>>(scene, prm);
        return;
      }
    if (prm.verification.exact_solution == "1d consolidation")
      {
        column = std::make_unique<OneDimensionalConsolidation<dim>>(scene, prm);
        column_pressure_points = std::make_unique<PointEvaluator<dim>>(
          flow.dof_handler(), column->pressure_points());
        column_displacement_points = std::make_unique<PointEvaluator<dim>>(
          flow.dof_handler(), column->displacement_points());
        return;
      }
    if (scene.initial_cracks.empty())
      throw InputError("entry 'Verification/Exact solution' = 'single crack "
                       "diffusion' needs an initial crack ('Cracks/Initial "
                       "cracks' is empty).");
    const LineSegment &crack = scene.initial_cracks.front();
    crack_length             = crack.length();
    const double D =
      coupling.fracture_permeability(coupling.given_aperture(), scene.dx) /
      (prm.material.fluid_viscosity *
       coupling.fracture_storage(coupling.given_aperture(), scene.dx));
    for (const double T_d : prm.verification.dimensionless_times)
      {
        const double t = T_d * crack_length * crack_length / D;
        if (t > prm.time.end_time * (1 + 1e-12))
          {
            std::ostringstream s;
            s << "entry 'Verification/Dimensionless times T_d': T_d = " << T_d
              << " is t = " << t << " s (D = " << D
              << " m^2/s, L = " << crack_length
              << " m), after 'Time/End time' = " << prm.time.end_time << " s.";
            throw InputError(s.str());
          }
        verification_times.push_back({T_d, t});
      }
    std::vector<Point<dim>> points;
    for (unsigned int k = 1; k <= prm.verification.n_points; ++k)
      {
        const double s = double(k) / prm.verification.n_points;
        Point<dim>   p;
        p[0] = crack.a[0] + s * (crack.b[0] - crack.a[0]);
        p[1] = crack.a[1] + s * (crack.b[1] - crack.a[1]);
        if (dim == 3)
          p[2] = 0.5 * (scene.lower_left[2] + scene.upper_right[2]);
        points.push_back(p);
      }
    verification_evaluator =
      std::make_unique<PointEvaluator<dim>>(flow.dof_handler(), points);
  }

  // @sect4{The output folder}
  //
  // Created only once the input has passed every check; it receives the
  // parameters actually used, so that a run can always be repeated.
  template <int dim>
  void
  HydraulicFractureProblem<dim>::open_output()
  {
    const bool root = Utilities::MPI::this_mpi_process(comm) == 0;
    if (root)
      {
        std::filesystem::create_directories(output_dir);
        std::ofstream used(output_dir + "/used_parameters.prm");
        prm_handler.print_parameters(used, ParameterHandler::PRM);
      }
    MPI_Barrier(comm);

    statistics.open(output_dir + "/statistics.csv",
                    std::string("step,time,dt,linear_iterations,p_min,p_max,"
                                "injected_volume,boundary_inflow_volume,"
                                "stored_volume,mass_balance_error") +
                      (prm.scene.kind == "pressure driven" ?
                         ",crack_pressure,solid_solves,solid_iterations,"
                         "solid_cg_iterations,bonds_broken,frozen_nodes,"
                         "fracture_zone_x_min,fracture_zone_x_max" :
                       prm.scene.kind == "consolidation" ?
                         ",skeleton_volume_change,residual_u,residual_p" :
                       prm.scene.kind == "fluid driven" ?
                         ",injection_pressure,crack_mouth_opening,"
                         "crack_length,crack_cells,crack_x_min,crack_x_max,"
                         "crack_y_min,crack_y_max,max_aperture,bonds_broken,"
                         "solid_solves,solid_iterations,solid_cg_iterations,"
                         "frozen_nodes,skeleton_volume_change,coupling_iterations" :
                         ""),
                    root);
    std::string header = "time";
    for (const auto &p : scene.probes)
      {
        std::ostringstream s;
        s << ",p(";
        for (unsigned int d = 0; d < dim; ++d)
          s << (d ? ";" : "") << p[d];
        s << ")";
        header += s.str();
      }
    probes.open(output_dir + "/probes.csv", header, root);
    if (prm.verification.exact_solution != "none")
      verification.open(output_dir + "/verification.csv",
                        dim == 2 ?
                          "quantity,x,y,t,computed,reference,abs_error" :
                          "quantity,x,y,z,t,computed,reference,abs_error",
                        root);
  }

  // The displacement as dim scalar Q1 fields u_x, u_y(, u_z): the nodes'
  // DoF indices are the scalar Q1 ones.
  template <int dim>
  TrilinosWrappers::MPI::Vector
  HydraulicFractureProblem<dim>::displacement_component(
    const unsigned int d) const
  {
    const auto                   &u = quasi_static->displacement();
    TrilinosWrappers::MPI::Vector owned(flow.dof_handler().locally_owned_dofs(),
                                        comm);
    for (std::size_t i = 0; i < solid->n_owned_nodes(); ++i)
      owned[solid->global_index[i]] = u[dim * i + d];
    owned.compress(VectorOperation::insert);
    TrilinosWrappers::MPI::Vector ghosted(
      flow.dof_handler().locally_owned_dofs(),
      flow.locally_relevant_dofs(),
      comm);
    ghosted = owned;
    return ghosted;
  }

  // @sect4{Mesh and node fields for ParaView}
  template <int dim>
  void
  HydraulicFractureProblem<dim>::write_vtu(const double time)
  {
    if (!prm.output.write_vtu)
      return;
    TimerOutput::Scope t(timer, "output");
    DataOut<dim>       data_out;
    data_out.attach_dof_handler(flow.dof_handler());
    data_out.add_data_vector(flow.pressure(), "pressure");
    if (solid)
      data_out.add_data_vector(node_damage, "node_damage");
    if (node_aperture.size())
      data_out.add_data_vector(node_aperture, "node_aperture");
    std::vector<TrilinosWrappers::MPI::Vector> displacement;
    if (quasi_static)
      {
        for (unsigned int d = 0; d < dim; ++d)
          displacement.push_back(displacement_component(d));
        for (unsigned int d = 0; d < dim; ++d)
          data_out.add_data_vector(displacement[d],
                                   std::string("u_") + "xyz"[d]);
      }
    Vector<float> zone(tria.n_active_cells()), permeability(zone.size()),
      damage(zone.size()), aperture(zone.size()), rank(zone.size());
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto &p   = coupling[cell->active_cell_index()];
          const auto  i   = cell->active_cell_index();
          zone[i]         = static_cast<float>(p.zone);
          permeability[i] = p.permeability;
          damage[i]       = p.damage;
          aperture[i]     = p.aperture;
          rank[i]         = tria.locally_owned_subdomain();
        }
    data_out.add_data_vector(zone, "zone");
    data_out.add_data_vector(permeability, "permeability");
    data_out.add_data_vector(damage, "element_damage");
    data_out.add_data_vector(aperture, "element_aperture");
    data_out.add_data_vector(rank, "mpi_rank");
    data_out.build_patches();
    // zlib's fastest level: deal.II's default (best compression) spent
    // 0.12 s of zlib per record on Ex. 1's 4221 nodes, a fifth of the
    // whole run; the files are 10-20 % larger.
    DataOutBase::VtkFlags vtk_flags;
    vtk_flags.compression_level = DataOutBase::VtkFlags::best_speed;
    data_out.set_flags(vtk_flags);
    // One .pvtu per output step and a .pvd time record beside it, for the
    // mesh fields and for the PD nodes alike.
    const auto write_record =
      [&](const auto &out, const std::string &base, auto &records) {
        records.emplace_back(time,
                             out.write_vtu_with_pvtu_record(
                               output_dir + "/", base, vtu_counter, comm, 4));
        if (Utilities::MPI::this_mpi_process(comm) == 0)
          {
            std::ofstream pvd(output_dir + "/" + base + ".pvd");
            DataOutBase::write_pvd_record(pvd, records);
          }
      };
    write_record(data_out, "solution", solution_records);
    if (solid)
      {
        Particles::DataOut<dim> particles_out;
        std::vector<std::string> names(1 + dim, "displacement");
        names[0] = "damage";
        std::vector<DataComponentInterpretation::DataComponentInterpretation>
          kinds(1 + dim,
                DataComponentInterpretation::component_is_part_of_vector);
        kinds[0] = DataComponentInterpretation::component_is_scalar;
        if (quasi_static)
          solid->copy_displacement_to_particles(quasi_static->displacement());
        particles_out.build_patches(solid->particles(), names, kinds);
        particles_out.set_flags(vtk_flags);
        write_record(particles_out, "pd_nodes", node_records);
      }
    ++vtu_counter;
  }

  // @sect4{A row of statistics.csv and probes.csv per step}
  //
  // The fluid balance is cumulative: stored = sum of int s (p^{n+1} - p^n)
  // over the steps (int s (p - p_0) while s stays fixed) must equal
  // the volume injected (sources and flux sides) plus the inflow through
  // pressure sides. Its relative error is what the linear solver left.
  template <int dim>
  void
  HydraulicFractureProblem<dim>::record_step(
    const unsigned int                         step,
    const double                               time,
    const double                               dt,
    const typename DarcyFlow<dim>::StepReport &report,
    const std::vector<double>                 &solid_columns)
  {
    injected += report.injected;
    boundary_inflow += report.boundary_inflow;
    // Pores and crack (S), and the skeleton's deformation (Q^T du).
    stored += report.stored_change + report.skeleton_change;
    const double scale =
      std::max({std::abs(stored),
                std::abs(injected) + std::abs(boundary_inflow),
                1e-300});
    const double error = (stored - injected - boundary_inflow) / scale;
    last_balance_error = error;
    const auto  &p     = flow.pressure();
    // Owned and ghost entries: the ghosts are other ranks' owned values, so
    // the global extremes are the same.
    double      local_min = 1e300, local_max = -1e300;
    const auto &local = p.trilinos_vector();
    for (int k = 0; k < local.MyLength(); ++k)
      {
        local_min = std::min(local_min, local[0][k]);
        local_max = std::max(local_max, local[0][k]);
      }
    std::vector<double> columns = {double(step),
                                   time,
                                   dt,
                                   double(report.linear_iterations),
                                   Utilities::MPI::min(local_min, comm),
                                   Utilities::MPI::max(local_max, comm),
                                   injected,
                                   boundary_inflow,
                                   stored,
                                   error};
    columns.insert(columns.end(), solid_columns.begin(), solid_columns.end());
    statistics.row(columns);
    std::vector<double> row = {time};
    for (const double v : probe_evaluator->evaluate(flow.pressure()))
      row.push_back(v);
    probes.row(row);
  }

  // @sect4{Sample lines and the exact-solution comparison}
  template <int dim>
  void
  HydraulicFractureProblem<dim>::record_samples(const double time)
  {
    const auto is_now = [&](const double t) {
      return std::abs(t - time) <= 1e-9 * std::max(prm.time.time_step, time);
    };
    const bool root = Utilities::MPI::this_mpi_process(comm) == 0;
    for (unsigned int k = 0; k < prm.output.sample_times.size(); ++k)
      if (is_now(prm.output.sample_times[k]))
        for (unsigned int l = 0; l < line_evaluators.size(); ++l)
          {
            // With a solid, the displacement along the line too.
            std::vector<std::vector<double>> u_values;
            std::string                      u_header;
            if (quasi_static)
              for (unsigned int d = 0; d < dim; ++d)
                {
                  u_values.push_back(
                    line_evaluators[l]->evaluate(displacement_component(d)));
                  u_header += std::string(",u_") + "xyz"[d];
                }
            CsvFile     file;
            std::string header;
            for (unsigned int d = 0; d < dim; ++d)
              header += std::string(1, "xyz"[d]) + ",";
            file.open(output_dir + "/sample_line_" + std::to_string(l) +
                        "_time_" + std::to_string(k) + ".csv",
                      header + "arc_length,pressure" + u_header,
                      root);
            const auto &points = line_evaluators[l]->points();
            const auto  values = line_evaluators[l]->evaluate(flow.pressure());
            for (unsigned int i = 0; i < points.size(); ++i)
              {
                std::vector<double> row;
                for (unsigned int d = 0; d < dim; ++d)
                  row.push_back(points[i][d]);
                row.push_back(points[i].distance(points[0]));
                row.push_back(values[i]);
                for (const auto &u : u_values)
                  row.push_back(u[i]);
                file.row(row);
              }
          }

    for (auto &v : verification_times)
      if (is_now(v.time))
        {
          const auto &points = verification_evaluator->points();
          const auto values = verification_evaluator->evaluate(flow.pressure());
          const auto  &crack = scene.initial_cracks.front();
          const double P0    = prm.verification.reference_pressure;
          v.max_error        = 0;
          for (unsigned int i = 0; i < points.size(); ++i)
            {
              const Point<2> p2(points[i][0], points[i][1]);
              const double   x_over_L = crack.a.distance(p2) / crack_length;
              const double   computed = values[i] / P0;
              const double   reference =
                SingleCrackDiffusion::pressure_ratio(x_over_L, v.T_d);
              const double error = std::abs(computed - reference);
              v.max_error        = std::max(v.max_error, error);
              std::vector<double> row;
              for (unsigned int d = 0; d < dim; ++d)
                row.push_back(points[i][d]);
              row.insert(row.end(), {time, computed, reference, error});
              verification.row("P/P0", row);
            }
        }
  }

  template <int dim>
  void
  HydraulicFractureProblem<dim>::print_verification_summary() const
  {
    if (verification_times.empty())
      return;
    pcout << "Verification: single crack diffusion (paper Ex. 2), P/P0 at "
          << prm.verification.n_points
          << " points along the crack, dx = " << scene.dx
          << " m, theta = " << prm.time.theta << std::endl;
    double worst = 0;
    for (const auto &v : verification_times)
      {
        pcout << "  T_d = " << std::fixed << std::setprecision(3) << v.T_d
              << ": max |P - P_exact|/P0 = " << std::setprecision(4)
              << v.max_error << std::endl;
        worst = std::max(worst, v.max_error);
      }
    pcout << "  worst = " << std::fixed << std::setprecision(4) << worst
          << " (target <= " << prm.verification.tolerance
          << "): " << (worst <= prm.verification.tolerance ? "met" : "NOT met")
          << std::endl;
    pcout.get_stream().unsetf(std::ios_base::floatfield);
  }

  template <int dim>
  bool
  HydraulicFractureProblem<dim>::is_sample_time(const double time) const
  {
    const double tiny = 1e-9 * prm.time.time_step;
    return std::any_of(prm.output.sample_times.begin(),
                       prm.output.sample_times.end(),
                       [&](const double t) { return std::abs(t - time) <= tiny; });
  }

  // @sect4{Time steps that land on every stop}
  template <int dim>
  std::vector<double>
  HydraulicFractureProblem<dim>::stop_times() const
  {
    std::vector<double> stops = {prm.time.end_time};
    for (const double t : prm.output.sample_times)
      stops.push_back(t);
    for (const auto &v : verification_times)
      stops.push_back(v.time);
    if (sneddon || column)
      for (const double t : prm.verification.check_times)
        stops.push_back(t);
    if (prm.time.refined_time_step > 0 && prm.time.refine_after > 0 &&
        prm.time.refine_after < prm.time.end_time)
      stops.push_back(prm.time.refine_after);
    std::sort(stops.begin(), stops.end());
    return stops;
  }

  template <int dim>
  double
  HydraulicFractureProblem<dim>::step_size(
    const double               time,
    const std::vector<double> &stops) const
  {
    const double tiny = 1e-9 * prm.time.time_step;
    const double base =
      (prm.time.refined_time_step > 0 && time >= prm.time.refine_after - tiny) ?
        prm.time.refined_time_step :
        prm.time.time_step;
    const double next_stop =
      *std::find_if(stops.begin(), stops.end(), [&](const double s) {
        return s > time + tiny;
      });
    double dt = std::min(base, next_stop - time);
    // Avoid a sliver of a step just before a stop.
    if (next_stop - (time + dt) < 1e-3 * base)
      dt = next_stop - time;
    return dt;
  }

  // @sect4{The flow-only scene}
  //
  // Darcy flow in a skeleton that does not move: the theta scheme of
  // Eq. 3.3.2 each step. Steps are shortened to land exactly on sample and
  // verification times.
  template <int dim>
  void
  HydraulicFractureProblem<dim>::run_flow_only()
  {
    const std::vector<double> stops = stop_times();
    const double              end   = prm.time.end_time;
    double                    time  = 0;
    unsigned int              step  = 0;
    write_vtu(0.);
    record_samples(0.);
    const double tiny = 1e-9 * prm.time.time_step;
    while (time < end - tiny)
      {
        const double dt = step_size(time, stops);
        typename DarcyFlow<dim>::StepReport report;
        {
          TimerOutput::Scope t(timer, "flow step (assembly and solve)");
          try
            {
              report = flow.advance(time, dt, coupling, properties_changed);
            }
          catch (const NumericalError &e)
            {
              std::ostringstream s;
              s << "step " << step + 1 << ": " << e.what();
              throw NumericalError(s.str());
            }
        }
        properties_changed = false;
        time = (std::abs(time + dt - end) <= tiny) ? end : time + dt;
        ++step;
        record_step(step, time, dt, report);
        record_samples(time);
        const bool last = time >= end - tiny;
        if (step % prm.output.interval == 0 || last)
          {
            write_vtu(time);
            if (!is_quiet())
              pcout << "step " << std::setw(6) << step
                    << "  t = " << std::scientific << std::setprecision(4)
                    << time << " s  " << std::fixed << std::setprecision(1)
                    << std::setw(5) << (end > 0 ? 100. * time / end : 100.)
                    << " %  CG " << report.linear_iterations << std::endl;
            pcout.get_stream().unsetf(std::ios_base::floatfield);
          }
      }
  }

  // @sect4{The pressure-driven scene (paper Sect. 4.3)}
  //
  // The crack pressure p_c(t) is prescribed on the nodes of the
  // fracture-zone elements. Each step: the Darcy solve with that pressure
  // (the fluid seeps into the rock), then the quasi-static solid under the
  // nodal pore pressure, breaking bonds until none breaks, then damage,
  // zones and properties for the next step. As the crack grows its new
  // fracture-zone nodes receive p_c too. The coupling is one-way (the
  // paper's Sect. 4.3): the skeleton's strain rate does not enter the flow,
  // unless 'Pressure driven/Two-way coupling = true', which runs the step
  // through StaggeredHydraulicFracture as the fluid-driven scene does.
  //
  // "The crack" is the fracture zone plus the cells the initial cracks run
  // through: at a notch's ends the nodes have only about half the damage of
  // the nodes along it (only the bonds towards the notch are cut), so the
  // end cells fall into the transition zone, and the pressurised notch
  // would be one cell shorter at each end than the notch itself (on mesh 1
  // of Ex. 3, 0.08 m instead of 0.10 m).
  template <int dim>
  void
  HydraulicFractureProblem<dim>::update_crack_nodes()
  {
    std::vector<types::global_dof_index> nodes, dofs(
                                                  flow.dof_handler()
                                                    .get_fe()
                                                    .n_dofs_per_cell());
    const auto on_initial_crack = [&](const auto &cell) {
      // A crack through the cell cuts one of its diagonals (vertices 0-3
      // and 1-2 in deal.II's numbering).
      for (const auto &crack : scene.initial_cracks)
        for (const auto &[a, b] : {std::pair<unsigned, unsigned>{0, 3}, {1, 2}})
          if (crack.cuts(Point<2>(cell->vertex(a)[0], cell->vertex(a)[1]),
                         Point<2>(cell->vertex(b)[0], cell->vertex(b)[1])))
            return true;
      return false;
    };
    for (const auto &cell : flow.dof_handler().active_cell_iterators())
      if (!cell->is_artificial() &&
          (coupling[cell->active_cell_index()].zone == Zone::fracture ||
           on_initial_crack(cell)))
        {
          cell->get_dof_indices(dofs);
          nodes.insert(nodes.end(), dofs.begin(), dofs.end());
        }
    flow.set_crack_nodes(nodes);
  }

  template <int dim>
  std::pair<double, double>
  HydraulicFractureProblem<dim>::fracture_zone_extent() const
  {
    double lo = 1e300, hi = -1e300;
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned() &&
          coupling[cell->active_cell_index()].zone == Zone::fracture)
        {
          lo = std::min(lo, cell->center()[0]);
          hi = std::max(hi, cell->center()[0]);
        }
    lo = Utilities::MPI::min(lo, comm);
    hi = Utilities::MPI::max(hi, comm);
    // The tips are the outer faces of the outermost fracture cells.
    return lo > hi ? std::make_pair(0., 0.) :
                     std::make_pair(lo - 0.5 * scene.dx, hi + 0.5 * scene.dx);
  }

  template <int dim>
  void
  HydraulicFractureProblem<dim>::run_pressure_driven()
  {
    const std::vector<double> stops = stop_times();
    const double              end   = prm.time.end_time;
    const double              tiny  = 1e-9 * prm.time.time_step;
    const auto p_crack = [&](const double t) {
      return scene.crack_pressure->value(Point<1>(t));
    };
    double       time = 0;
    unsigned int step = 0;
    // The notch: its fracture zone and the initial cracks' ends; a
    // fracture cell beyond it is propagation.
    auto notch_extent = fracture_zone_extent();
    for (const auto &crack : scene.initial_cracks)
      {
        notch_extent.first =
          std::min({notch_extent.first, crack.a[0], crack.b[0]});
        notch_extent.second =
          std::max({notch_extent.second, crack.a[0], crack.b[0]});
      }
    write_vtu(0.);
    while (time < end - tiny)
      {
        const double dt = step_size(time, stops);
        update_crack_nodes();
        typename DarcyFlow<dim>::StepReport report;
        typename QuasiStaticSolver<dim>::Report solid_report;
        try
          {
            if (staggered)
              {
                // Two-way: the flow also sees the skeleton's volume change.
                TimerOutput::Scope t(timer, "staggered step (flow and solid)");
                const auto both = staggered->advance(
                  time, dt, coupling, properties_changed, step + 1);
                report       = both.flow;
                solid_report = both.solid;
              }
            else
              {
                {
                  TimerOutput::Scope t(timer,
                                       "flow step (assembly and solve)");
                  report =
                    flow.advance(time, dt, coupling, properties_changed);
                }
                TimerOutput::Scope t(timer, "solid (equilibrium and breaking)");
                quasi_static->set_pore_pressure(
                  flow.pressure(), prm.material.biot_coefficient);
                solid_report = quasi_static->solve(step + 1, time + dt);
              }
          }
        catch (const NumericalError &e)
          {
            std::ostringstream s;
            s << "step " << step + 1 << ": " << e.what();
            throw NumericalError(s.str());
          }
        time = (std::abs(time + dt - end) <= tiny) ? end : time + dt;
        ++step;
        update_properties(solid_report.bonds_broken > 0);
        if (solid_report.cascade_capped && !is_quiet())
          pcout << "step " << step << ": the cascade reached 'Solid/Maximum "
                << "cascade rounds' = " << prm.solid.max_cascade_rounds
                << "; bonds beyond s_c remain for the next step" << std::endl;
        const auto extent = fracture_zone_extent();
        record_step(step,
                    time,
                    dt,
                    report,
                    {p_crack(time),
                     double(solid_report.solves),
                     double(solid_report.iterations),
                     double(solid_report.linear_iterations),
                     double(solid_report.bonds_broken),
                     double(solid_report.frozen_nodes),
                     extent.first,
                     extent.second});
        record_samples(time);
        if (sneddon)
          {
            // Initiation first: a check in the step that breaks the first
            // bonds then knows that its stretch is no longer a first-break
            // estimate.
            if (solid_report.bonds_broken > 0)
              sneddon->record_initiation(time,
                                         sneddon->load(time),
                                         sneddon->load(time) - sneddon->load(time - dt),
                                         verification);
            for (const double t : prm.verification.check_times)
              if (std::abs(t - time) <= tiny)
                sneddon->record_opening(*solid,
                                        quasi_static->displacement(),
                                        time,
                                        sneddon->load(time),
                                        quasi_static->critical_stretch(),
                                        verification);
            if (extent.first < notch_extent.first - 0.5 * scene.dx ||
                extent.second > notch_extent.second + 0.5 * scene.dx)
              sneddon->record_propagation(time, sneddon->load(time), verification);
          }
        const bool last         = time >= end - tiny;
        const bool sample       = is_sample_time(time);
        // Every step that breaks bonds is written: the growth happens in few.
        if (step % prm.output.interval == 0 || last || sample ||
            solid_report.bonds_broken > 0)
          {
            write_vtu(time);
            if (!is_quiet())
              pcout << "step " << std::setw(6) << step << "  t = "
                    << std::scientific << std::setprecision(4) << time
                    << " s  p_c = " << std::setprecision(4) << p_crack(time)
                    << " Pa  solid: " << solid_report.solves << " solve(s), "
                    << solid_report.iterations << " it, CG "
                    << solid_report.linear_iterations << ", bonds broken "
                    << solid_report.bonds_broken << std::endl;
            pcout.get_stream().unsetf(std::ios_base::floatfield);
          }
      }
    if (sneddon)
      {
        const auto extent = fracture_zone_extent();
        sneddon->set_final_tips(extent.first, extent.second);
      }
  }

  // @sect4{The consolidation scene (paper Sect. 3.4.1, Ex. 1)}
  //
  // The skeleton and the pore fluid in one system each step
  // (MonolithicConsolidation). The loads act from t = 0+: the first solve
  // is the undrained response (dt = 0, no time for the fluid to move), the
  // state from which the theta scheme starts. Bonds do not break.
  template <int dim>
  void
  HydraulicFractureProblem<dim>::run_consolidation()
  {
    const std::vector<double> stops = stop_times();
    const double              end   = prm.time.end_time;
    const double              tiny  = 1e-9 * prm.time.time_step;
    const auto                step_once =
      [&](const double time, const double dt, const unsigned int step) {
        TimerOutput::Scope t(timer, "consolidation step (u-p solve)");
        try
          {
            return consolidation->advance(
              time, dt, coupling, properties_changed, step);
          }
        catch (const NumericalError &e)
          {
            std::ostringstream s;
            s << "step " << step << ": " << e.what();
            throw NumericalError(s.str());
          }
      };
    const auto record = [&](const unsigned int step,
                            const double       time,
                            const double       dt,
                            const auto        &report) {
      record_step(step,
                  time,
                  dt,
                  report.flow,
                  {report.flow.skeleton_change,
                   report.residual_u,
                   report.residual_p});
      record_samples(time);
      if (column)
        for (const double t : prm.verification.check_times)
          if (std::abs(t - time) <= tiny)
            column->record(
              time,
              column_pressure_points->evaluate(flow.pressure()),
              column_displacement_points->evaluate(displacement_component(0)),
              verification);
    };

    double       time = 0;
    unsigned int step = 0;
    record(step, time, 0., step_once(time, 0., step));
    properties_changed = false;
    write_vtu(0.);
    if (!is_quiet())
      pcout << "u-p system: " << consolidation->n_unknowns()
            << " unknowns, MUMPS "
            << (consolidation->is_symmetric() ? "LDL^T" : "LU") << ", "
            << consolidation->factor_entries() << " entries in the factors"
            << std::endl;
    while (time < end - tiny)
      {
        const double dt     = step_size(time, stops);
        const auto   report = step_once(time, dt, step + 1);
        time = (std::abs(time + dt - end) <= tiny) ? end : time + dt;
        ++step;
        record(step, time, dt, report);
        const bool last = time >= end - tiny;
        if (step % prm.output.interval == 0 || last)
          {
            write_vtu(time);
            if (!is_quiet())
              pcout << "step " << std::setw(6) << step << "  t = "
                    << std::scientific << std::setprecision(4) << time
                    << " s  u-p solves " << report.iterations << ", |r_u| "
                    << std::setprecision(2) << report.residual_u << ", |r_p| "
                    << report.residual_p << std::endl;
            pcout.get_stream().unsetf(std::ios_base::floatfield);
          }
      }
  }

  // @sect4{The fluid-driven scene (paper Sect. 3.4.3, Ex. 5 and 6)}
  //
  // Injection at a point drives the crack. Each step follows the flow
  // chart of the paper's Fig. 3: the pressure with the skeleton's lagged
  // volume change, the solid with bond breaking (StaggeredHydraulicFracture),
  // then damage, zones, aperture and permeability for the next step
  // (update_properties). Unlike the pressure-driven scene nothing is
  // prescribed on the crack: its pressure is what the injected fluid makes.
  template <int dim>
  std::vector<double>
  HydraulicFractureProblem<dim>::fluid_driven_columns(
    const typename StaggeredHydraulicFracture<dim>::Report &report)
  {
    const double p_injection = injection_point->evaluate(flow.pressure())[0];
    double       mouth       = 0;
    for (unsigned int d = 0; d < dim; ++d)
      {
        const auto u = mouth_points->evaluate(displacement_component(d));
        mouth += (u[1] - u[0]) * mouth_normal[d];
      }
    const auto cluster =
      FractureZoneCluster<dim>::around(scene.sources.front().location,
                                       tria,
                                       coupling,
                                       scene.lower_left,
                                       scene.dx);
    double max_aperture = 0;
    if (node_aperture.size())
      max_aperture = node_aperture.linfty_norm();
    return {p_injection,
            mouth,
            cluster.length,
            double(cluster.n_cells),
            cluster.lower[0],
            cluster.upper[0],
            cluster.lower[1],
            cluster.upper[1],
            max_aperture,
            double(report.solid.bonds_broken),
            double(report.solid.solves),
            double(report.solid.iterations),
            double(report.solid.linear_iterations),
            double(report.solid.frozen_nodes),
            report.flow.skeleton_change,
            double(report.coupling_iterations)};
  }

  template <int dim>
  void
  HydraulicFractureProblem<dim>::run_fluid_driven()
  {
    const std::vector<double> stops = stop_times();
    const double              end   = prm.time.end_time;
    const double              tiny  = 1e-9 * prm.time.time_step;
    double                    time  = 0;
    unsigned int              step  = 0;
    fluid_driven_history          = std::make_unique<FluidDrivenHistory>(
      scene.sources.front().location[0], scene.dx);
    write_vtu(0.);
    record_samples(0.);
    while (time < end - tiny)
      {
        const double dt = step_size(time, stops);
        typename StaggeredHydraulicFracture<dim>::Report report;
        {
          TimerOutput::Scope t(timer, "staggered step (flow and solid)");
          report =
            staggered->advance(time, dt, coupling, properties_changed, step + 1);
        }
        time = (std::abs(time + dt - end) <= tiny) ? end : time + dt;
        ++step;
        if (report.solid.cascade_capped && !is_quiet())
          pcout << "step " << step << ": the cascade reached 'Solid/Maximum "
                << "cascade rounds' = " << prm.solid.max_cascade_rounds
                << "; bonds beyond s_c remain for the next step" << std::endl;
        update_properties(report.solid.bonds_broken > 0);
        const auto columns = fluid_driven_columns(report);
        record_step(step, time, dt, report.flow, columns);
        record_samples(time);
        const bool last   = time >= end - tiny;
        const bool sample = is_sample_time(time);
        fluid_driven_history->record({time,
                                      columns[0],
                                      columns[1],
                                      columns[2],
                                      columns[4],
                                      columns[5],
                                      static_cast<unsigned int>(columns[9]),
                                      report.coupling_iterations,
                                      last_balance_error},
                                     sample);
        if (step % prm.output.interval == 0 || last || sample)
          {
            write_vtu(time);
            if (!is_quiet())
              pcout << "step " << std::setw(6) << step << "  t = "
                    << std::scientific << std::setprecision(4) << time
                    << " s  p_inj = " << columns[0] << " Pa  CMOD "
                    << columns[1] << " m  crack " << std::fixed
                    << std::setprecision(3) << columns[2] << " m  CG "
                    << report.flow.linear_iterations << "/"
                    << report.solid.linear_iterations << "  coupling it "
                    << report.coupling_iterations << "  bonds broken "
                    << report.solid.bonds_broken << std::endl;
            pcout.get_stream().unsetf(std::ios_base::floatfield);
          }
      }
  }

  // @sect4{run()}
  template <int dim>
  void
  HydraulicFractureProblem<dim>::run()
  {
    Timer wall;
    setup();
    open_output();
    if (!is_quiet())
      {
        pcout << "hfpd: " << dim << "D '" << prm.scene.kind << "' scene, "
              << flow.dof_handler().n_dofs() << " pressure DoFs on "
              << Utilities::MPI::n_mpi_processes(comm) << " rank(s)";
        if (solid)
          pcout << ", " << flow.dof_handler().n_dofs() << " PD nodes with "
                << solid->n_global_bonds() << " bonds";
        pcout << "; output in " << output_dir << "/" << std::endl;
      }
    if (prm.scene.kind == "flow only")
      run_flow_only();
    else if (prm.scene.kind == "pressure driven")
      run_pressure_driven();
    else if (prm.scene.kind == "consolidation")
      run_consolidation();
    else if (prm.scene.kind == "fluid driven")
      run_fluid_driven();
    print_verification_summary();
    if (sneddon)
      sneddon->print_summary(pcout);
    if (column)
      column->print_summary(pcout);
    if (fluid_driven_history)
      // The iteration counts depend on the partition (the inexact solves'
      // paths); quiet runs, the tests, print the results only.
      fluid_driven_history->print(pcout, !is_quiet());
    if (prm.output.timing)
      {
        timer.print_wall_time_statistics(comm);
        pcout << "Peak memory (sum over ranks): " << std::fixed
              << std::setprecision(1) << peak_memory_over_ranks(comm) / 1048576.
              << " MiB" << std::endl;
        pcout.get_stream().unsetf(std::ios_base::floatfield);
      }
    if (!is_quiet())
      pcout << "Wall time: " << std::setprecision(3) << wall.wall_time() << " s"
            << std::endl;
  }

  template class HydraulicFractureProblem<2>;
  template class HydraulicFractureProblem<3>;
} // namespace hfpd
