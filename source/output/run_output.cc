#include <deal.II/base/mpi.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/particles/data_out.h>

#include <hfpd/errors.h>
#include <hfpd/output/run_output.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace hfpd
{
  namespace
  {
    // The largest cumulative fluid-balance error a run may reach: well
    // above what the coupling's and the solvers' tolerances leave (at most
    // 6e-5 in the tests, 3e-5 in the extremes matrix), well below a run
    // that has lost its fluid (1.5 for the stabilised single pass in a
    // tight rock).
    constexpr double max_balance_error = 1e-2;
  } // namespace

  template <int dim>
  RunOutput<dim>::RunOutput(const SceneFields<dim> &fields)
    : fields(fields)
    , output_dir(fields.prm.scene.output_directory)
  {
    const auto &dofs = fields.flow.dof_handler();
    probe_evaluator =
      std::make_unique<PointEvaluator<dim>>(dofs, fields.scene.probes);
    for (const auto &line : fields.scene.sample_lines)
      {
        std::vector<Point<dim>> points;
        for (unsigned int k = 0; k < line.n_points; ++k)
          points.push_back(line.start + (line.end - line.start) *
                                          (double(k) / (line.n_points - 1)));
        line_evaluators.push_back(
          std::make_unique<PointEvaluator<dim>>(dofs, points));
      }
  }

  template <int dim>
  void
  RunOutput<dim>::open(const ParameterHandler         &prm_handler,
                       const std::vector<std::string> &columns,
                       const bool                      with_verification)
  {
    kind_columns    = columns;
    const bool root = Utilities::MPI::this_mpi_process(fields.comm) == 0;
    // Rank 0 creates the folder; every rank learns whether it could, so
    // that all stop together instead of waiting for rank 0 in the next
    // collective call.
    std::string failure;
    if (root)
      {
        std::error_code error;
        if (output_dir.empty())
          failure = "it is empty";
        else if (std::filesystem::create_directories(output_dir, error); error)
          failure = "it cannot be created: " + error.message();
        else
          {
            std::ofstream used(output_dir + "/used_parameters.prm");
            prm_handler.print_parameters(used, ParameterHandler::PRM);
            if (!used)
              failure = "used_parameters.prm cannot be written in it";
          }
      }
    failure = Utilities::MPI::broadcast(fields.comm, failure, 0);
    if (!failure.empty())
      throw InputError("entry 'Scene/Output directory' = '" + output_dir +
                       "': " + failure +
                       "; give a folder this user can write.");

    std::string header = "step,time,dt,linear_iterations,p_min,p_max,"
                         "injected_volume,boundary_inflow_volume,"
                         "stored_volume,stabilisation_volume,"
                         "mass_balance_error";
    for (const auto &c : kind_columns)
      header += "," + c;
    // A rigid plate's displacement and reaction, so that a run shows the
    // plate's equilibrium (a force plate: the reaction equals the load).
    if (has_plate())
      header += ",plate_displacement,plate_reaction";
    const auto resume_size = [&](const unsigned int file) {
      return resume_sizes.empty() ? -1L : long(resume_sizes.at(file));
    };
    // Only rank 0 opens them; a file it cannot write or resume stops
    // every rank.
    failure.clear();
    try
      {
        statistics.open(output_dir + "/statistics.csv",
                        header,
                        root,
                        resume_size(0));
        std::string probe_header = "time";
        for (const auto &p : fields.scene.probes)
          {
            std::ostringstream s;
            s << ",p(";
            for (unsigned int d = 0; d < dim; ++d)
              s << (d ? ";" : "") << p[d];
            s << ")";
            probe_header += s.str();
          }
        probes.open(output_dir + "/probes.csv",
                    probe_header,
                    root,
                    resume_size(1));
        if (with_verification)
          verification_file.open(
            output_dir + "/verification.csv",
            dim == 2 ? "quantity,x,y,t,computed,reference,abs_error" :
                       "quantity,x,y,z,t,computed,reference,abs_error",
            root,
            resume_size(2));
      }
    catch (const InputError &e)
      {
        failure = e.what();
      }
    failure = Utilities::MPI::broadcast(fields.comm, failure, 0);
    if (!failure.empty())
      throw InputError(failure);
  }

  template <int dim>
  void
  RunOutput<dim>::record_step(const unsigned int     step,
                              const double           time,
                              const double           dt,
                              const StepResult<dim> &result)
  {
    const auto &report = result.flow;
    injected += report.injected;
    boundary_inflow += report.boundary_inflow;
    // The pressure stabilisation's flux through the pressure sides: part
    // of the balance, shown apart from the Darcy inflow.
    stabilisation += report.stabilisation_inflow;
    // Pores and crack (S), and the skeleton's deformation (Q^T du).
    stored += report.stored_change + report.skeleton_change;
    const double scale = std::max(
      {std::abs(stored),
       std::abs(injected) + std::abs(boundary_inflow) + std::abs(stabilisation),
       1e-300});
    const double error =
      (stored - injected - boundary_inflow - stabilisation) / scale;
    last_balance_error = error;
    const auto &p      = fields.flow.pressure();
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
                                   Utilities::MPI::min(local_min, fields.comm),
                                   Utilities::MPI::max(local_max, fields.comm),
                                   injected,
                                   boundary_inflow,
                                   stored,
                                   stabilisation,
                                   error};
    if (result.columns.size() != kind_columns.size())
      throw std::logic_error("statistics.csv: the scene kind declared " +
                             std::to_string(kind_columns.size()) +
                             " columns but gave " +
                             std::to_string(result.columns.size()));
    for (unsigned int k = 0; k < kind_columns.size(); ++k)
      {
        if (result.columns[k].first != kind_columns[k])
          throw std::logic_error("statistics.csv: column '" + kind_columns[k] +
                                 "' expected, '" + result.columns[k].first +
                                 "' given");
        columns.push_back(result.columns[k].second);
      }
    if (has_plate())
      {
        columns.push_back(fields.quasi_static->plate_displacement());
        columns.push_back(fields.quasi_static->plate_reaction());
      }
    statistics.row(columns);
    std::vector<double> row = {time};
    for (const double v : probe_evaluator->evaluate(p))
      row.push_back(v);
    probes.row(row);
    // The step's rows are written; a run that has lost track of its fluid
    // stops here rather than going on with results that mean nothing.
    if (!(std::abs(error) <= max_balance_error))
      {
        std::ostringstream s;
        s << "step " << step << " (t = " << time
          << " s): the fluid balance fails: (stored - injected - inflow)/"
             "scale = "
          << error << ", beyond " << max_balance_error << " (stored " << stored
          << ", injected " << injected << ", boundary inflow "
          << boundary_inflow << " m^" << dim
          << "). A coupling that did not converge (a "
          << "tighter 'Fluid driven/Coupling tolerance', or 'Coupling "
             "scheme = monolithic'), a pressure solver stopped early "
             "('Linear solver/Relative tolerance') or a cascade of detached "
             "nodes are the usual causes.";
        throw NumericalError(s.str());
      }
  }

  template <int dim>
  void
  RunOutput<dim>::record_samples(const TimeGrid &time)
  {
    const bool  root = Utilities::MPI::this_mpi_process(fields.comm) == 0;
    const auto &sample_times = fields.prm.output.sample_times;
    for (unsigned int k = 0; k < sample_times.size(); ++k)
      if (time.is_at(sample_times[k]))
        for (unsigned int l = 0; l < line_evaluators.size(); ++l)
          {
            // With a solid, the displacement along the line too.
            std::vector<std::vector<double>> u_values;
            std::string                      u_header;
            if (fields.quasi_static)
              for (unsigned int d = 0; d < dim; ++d)
                {
                  u_values.push_back(line_evaluators[l]->evaluate(
                    fields.displacement_component(d)));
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
            const auto  values =
              line_evaluators[l]->evaluate(fields.flow.pressure());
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
  }

  template <int dim>
  void
  RunOutput<dim>::serialize(Checkpoint<dim> &checkpoint)
  {
    checkpoint.value("output/injected", injected);
    checkpoint.value("output/boundary inflow", boundary_inflow);
    checkpoint.value("output/stored", stored);
    checkpoint.value("output/stabilisation", stabilisation);
    checkpoint.value("output/balance error", last_balance_error);
    checkpoint.value("output/vtu counter", vtu_counter);
    for (auto *records : {&solution_records, &node_records})
      {
        const std::string        name = records == &solution_records ?
                                          "output/solution records" :
                                          "output/node records";
        std::vector<double>      times;
        std::vector<std::string> files;
        for (const auto &[t, file] : *records)
          {
            times.push_back(t);
            files.push_back(file);
          }
        checkpoint.values(name + " times", times);
        checkpoint.texts(name + " files", files);
        records->clear();
        for (std::size_t k = 0; k < times.size(); ++k)
          records->emplace_back(times[k], files.at(k));
      }
    std::vector<double> sizes = {double(statistics.size()),
                                 double(probes.size()),
                                 double(verification_file.size())};
    checkpoint.values("output/csv sizes", sizes);
    if (!checkpoint.saving())
      resume_sizes = sizes;
  }

  template <int dim>
  void
  RunOutput<dim>::write_vtu(const double time)
  {
    if (!fields.prm.output.write_vtu)
      return;
    TimerOutput::Scope t(fields.timer, "output");
    const auto        &flow = fields.flow;
    DataOut<dim>       data_out;
    data_out.attach_dof_handler(flow.dof_handler());
    data_out.add_data_vector(flow.pressure(), "pressure");
    if (fields.solid)
      data_out.add_data_vector(fields.node_damage, "node_damage");
    if (fields.node_aperture.size())
      data_out.add_data_vector(fields.node_aperture, "node_aperture");
    std::vector<TrilinosWrappers::MPI::Vector> displacement;
    if (fields.quasi_static)
      {
        for (unsigned int d = 0; d < dim; ++d)
          displacement.push_back(fields.displacement_component(d));
        for (unsigned int d = 0; d < dim; ++d)
          data_out.add_data_vector(displacement[d],
                                   std::string("u_") + "xyz"[d]);
      }
    TrilinosWrappers::MPI::Vector peridynamic;
    if (fields.solid && fields.scene.is_hybrid())
      {
        peridynamic = fields.peridynamic_nodes();
        data_out.add_data_vector(peridynamic, "peridynamic");
      }
    const auto   &tria = fields.tria;
    Vector<float> zone(tria.n_active_cells()), permeability(zone.size()),
      damage(zone.size()), aperture(zone.size()), rank(zone.size());
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto  i   = cell->active_cell_index();
          const auto &p   = fields.coupling[i];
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
                             out.write_vtu_with_pvtu_record(output_dir + "/",
                                                            base,
                                                            vtu_counter,
                                                            fields.comm,
                                                            4));
        if (Utilities::MPI::this_mpi_process(fields.comm) == 0)
          {
            std::ofstream pvd(output_dir + "/" + base + ".pvd");
            DataOutBase::write_pvd_record(pvd, records);
          }
      };
    write_record(data_out, "solution", solution_records);
    if (fields.solid)
      {
        Particles::DataOut<dim>  particles_out;
        std::vector<std::string> names(1 + dim, "displacement");
        names[0] = "damage";
        std::vector<DataComponentInterpretation::DataComponentInterpretation>
          kinds(1 + dim,
                DataComponentInterpretation::component_is_part_of_vector);
        kinds[0] = DataComponentInterpretation::component_is_scalar;
        if (fields.quasi_static)
          fields.solid->copy_displacement_to_particles(
            fields.quasi_static->displacement());
        particles_out.build_patches(fields.solid->particles(), names, kinds);
        particles_out.set_flags(vtk_flags);
        write_record(particles_out, "pd_nodes", node_records);
      }
    ++vtu_counter;
  }

  template class RunOutput<2>;
  template class RunOutput<3>;
} // namespace hfpd
