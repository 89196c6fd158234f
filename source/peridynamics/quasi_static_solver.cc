#include <hfpd/errors.h>
#include <hfpd/peridynamics/adr_solver.h>
#include <hfpd/peridynamics/hanging_vertices.h>
#include <hfpd/peridynamics/newton_amg_solver.h>
#include <hfpd/peridynamics/peridynamic_zone_growth.h>
#include <hfpd/peridynamics/quasi_static_solver.h>
#include <hfpd/timer_section.h>

#include <algorithm>
#include <cmath>

namespace hfpd
{
  double
  critical_stretch_from_fracture_energy(const int    dim,
                                        const double Gc,
                                        const double E,
                                        const double delta)
  {
    return dim == 2 ? std::sqrt(5 * numbers::PI * Gc / (12 * E * delta)) :
                      std::sqrt(5 * Gc / (6 * E * delta));
  }

  void
  check_solid_iteration(const std::string      &solver,
                        const SolidSolveResult &result,
                        const unsigned int      max_iterations,
                        const std::string      &entry,
                        const double            scale,
                        const double            tolerance,
                        const unsigned int      step,
                        const double            t)
  {
    const std::string where = "solid (" + solver + "), step " +
                              std::to_string(step) +
                              ", t = " + std::to_string(t) + ": ";
    if (!std::isfinite(result.residual))
      throw NumericalError(where + "the residual is not finite.");
    if (result.iterations >= max_iterations &&
        result.residual > tolerance * scale)
      throw NumericalError(
        where + "|r|/|r_0| = " + std::to_string(result.residual / scale) +
        " after " + std::to_string(result.iterations) + " iterations ('" +
        entry + "'); tolerance " + std::to_string(tolerance) + ".");
  }

  template <int dim>
  QuasiStaticSolver<dim>::QuasiStaticSolver(PeridynamicSolid<dim> &solid,
                                            const Parameters      &prm)
    : solid(solid)
    , prm(prm)
    , forces(solid, prm.material.youngs_modulus, prm.material.poissons_ratio)
    , bcs(solid)
    , s_c(prm.solid.critical_stretch > 0 ?
            prm.solid.critical_stretch :
            critical_stretch_from_fracture_energy(dim,
                                                  prm.material.fracture_energy,
                                                  prm.material.youngs_modulus,
                                                  solid.scene_of().horizon))
  {
    u.assign(dim * solid.n_local_nodes(), 0.);
    pore_pressure.assign(solid.n_local_nodes(), 0.);
    external.assign(dim * solid.n_owned_nodes(),
                    0.); // residual() before a solve
    if (solid.scene_of().is_graded())
      hanging = std::make_unique<HangingVertices<dim>>(solid);
    if (solid.scene_of().grows_zone())
      {
        // The cracks in the margin have damage already: their nodes turn
        // PD before the first solve.
        growth           = std::make_unique<PeridynamicZoneGrowth<dim>>(solid,
                                                              prm.peridynamics,
                                                              s_c);
        n_switched_nodes = growth->grow(u, 0, 0);
        if (n_switched_nodes > 0)
          forces.update_peridynamic_nodes();
      }
    if (prm.solid.solver == SolidSolver::adr)
      adr = std::make_unique<AdrSolver<dim>>(*this);
    else
      newton = std::make_unique<NewtonAmgSolver<dim>>(*this);
    update_frozen();
  }

  template <int dim>
  QuasiStaticSolver<dim>::~QuasiStaticSolver() = default;

  template <int dim>
  void
  QuasiStaticSolver<dim>::set_owned(std::vector<double> &values) const
  {
    if (hanging)
      hanging->interpolate(values);
    solid.halo_exchange().update(values, dim);
  }

  template <int dim>
  void
  QuasiStaticSolver<dim>::condense(std::vector<double> &r) const
  {
    if (hanging)
      hanging->condense(r);
  }

  template <int dim>
  void
  QuasiStaticSolver<dim>::set_free_displacement(
    const std::vector<double> &values)
  {
    const std::size_t n = dim * solid.n_owned_nodes();
    for (std::size_t k = 0; k < n; ++k)
      if (!is_frozen[k])
        u[k] = values[k];
    set_owned(u);
  }

  template <int dim>
  void
  QuasiStaticSolver<dim>::set_pore_pressure(
    const TrilinosWrappers::MPI::Vector &pressure,
    const BiotCoefficients              &coefficients)
  {
    std::vector<double> owned(solid.n_owned_nodes());
    for (std::size_t i = 0; i < owned.size(); ++i)
      owned[i] = pressure[solid.global_index[i]];
    set_pore_pressure(owned, coefficients);
  }

  template <int dim>
  void
  QuasiStaticSolver<dim>::set_pore_pressure(
    const std::vector<double> &owned,
    const BiotCoefficients    &coefficients)
  {
    std::copy(owned.begin(), owned.end(), pore_pressure.begin());
    solid.halo_exchange().update(pore_pressure, 1);
    biot = coefficients;
  }

  template <int dim>
  double
  QuasiStaticSolver<dim>::residual(const std::vector<double> &u_trial,
                                   std::vector<double>       &r) const
  {
    if (!cache_valid || u_trial != cached_u)
      {
        const auto scope = section(timer_output, "solid: force evaluation");
        std::vector<double> theta;
        forces.dilatation(u_trial, theta);
        forces.internal_force(u_trial, theta, cached_force);
        cached_u    = u_trial;
        cache_valid = true;
      }
    r.resize(cached_force.size());
    for (std::size_t k = 0; k < r.size(); ++k)
      r[k] = cached_force[k] + external[k];
    condense(r); // before the frozen rows go: a hanging row is frozen
    double norm2 = 0;
    for (std::size_t k = 0; k < r.size(); ++k)
      {
        r[k] = is_frozen[k] ? 0. : r[k];
        norm2 += r[k] * r[k];
      }
    return std::sqrt(Utilities::MPI::sum(norm2, solid.communicator()));
  }

  // Anchoring spreads from the prescribed nodes through intact bonds: a
  // breadth-first search on this rank, then the owners' flags go to the
  // halo copies, until no rank finds another anchored node.
  template <int dim>
  void
  QuasiStaticSolver<dim>::update_frozen()
  {
    const auto         &bonds    = solid.families();
    const std::size_t   n_local  = solid.n_local_nodes();
    const std::size_t   n_family = solid.n_family_nodes();
    const std::size_t   n_owned  = solid.n_owned_nodes();
    std::vector<double> anchored(n_local, 0.);
    // The finite element zone of a hybrid solid does not break and is held
    // by the sides (whose far-field vertices of a graded mesh may have no
    // bonds at all): its vertices anchor the PD nodes bonded to them.
    for (std::size_t i = 0; i < n_local; ++i)
      for (unsigned int d = 0; d < dim; ++d)
        if (bcs.constrained[dim * i + d] || !solid.peridynamic[i])
          anchored[i] = 1;
    types::global_dof_index n_anchored = 0, previous = 0;
    do
      {
        previous = n_anchored;
        std::vector<std::size_t> queue;
        for (std::size_t i = 0; i < n_family; ++i)
          if (anchored[i] > 0)
            queue.push_back(i);
        while (!queue.empty())
          {
            const std::size_t i = queue.back();
            queue.pop_back();
            for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
              {
                const std::size_t j = bonds.neighbour[k];
                if (bonds.broken[k] || anchored[j] > 0)
                  continue;
                anchored[j] = 1;
                if (j < n_family)
                  queue.push_back(j);
              }
          }
        const std::vector<double> found(anchored.begin() + n_owned,
                                        anchored.end());
        solid.halo_exchange().update(anchored, 1);
        for (std::size_t h = 0; h < found.size(); ++h)
          anchored[n_owned + h] = std::max(anchored[n_owned + h], found[h]);
        n_anchored = Utilities::MPI::sum<types::global_dof_index>(
          std::count(anchored.begin(), anchored.begin() + n_owned, 1.),
          solid.communicator());
    } while (n_anchored != previous);

    // Nearly detached nodes: with most of its family broken, a node's
    // linearised OSB stiffness is no longer positive (for nu < 1/4 the
    // dilatation term has a negative coefficient, which whole families
    // outweigh and a few bonds do not), and the tangent turns singular at
    // the corner where a crack meets a natural crack. Such a node is frozen
    // like a detached one. (The damage is that of the last bonds broken.)
    std::vector<double> weak(n_local, 0.);
    for (std::size_t i = 0; i < n_owned; ++i)
      weak[i] = solid.damage[i] >= prm.solid.detach_damage ? 1 : 0;
    solid.halo_exchange().update(weak, 1);

    is_frozen.assign(dim * n_local, false);
    is_frozen_column.assign(dim * n_local, false);
    std::size_t n_detached = 0;
    for (std::size_t i = 0; i < n_local; ++i)
      {
        const bool held  = anchored[i] > 0 && weak[i] == 0;
        const bool hangs = hanging && hanging->hanging()[i];
        for (unsigned int d = 0; d < dim; ++d)
          {
            const bool fixed       = bcs.constrained[dim * i + d] || !held;
            is_frozen[dim * i + d] = fixed || hangs;
            is_frozen_column[dim * i + d] = fixed && !hangs;
          }
        n_detached += (i < n_owned && !held);
      }
    n_frozen_nodes =
      Utilities::MPI::sum<types::global_dof_index>(n_detached,
                                                   solid.communicator());
  }

  template <int dim>
  double
  QuasiStaticSolver<dim>::update_loads(const double t)
  {
    const auto scope = section(timer_output, "solid: loads");
    bcs.update(t);
    for (std::size_t k = 0; k < u.size(); ++k)
      if (bcs.constrained[k])
        u[k] = bcs.value[k];
    if (hanging)
      set_owned(u); // a hanging vertex on a side follows its parents

    const std::size_t n_owned = solid.n_owned_nodes();
    external.assign(dim * n_owned, 0.);
    // A scene without the PD pore force (consolidation with the finite
    // element one: zero coefficients) skips its bond loop, as does a zero
    // pressure. The force on an owned node reads only local (owned and
    // halo) values.
    if ((biot.intact != 0 || biot.broken != 0) &&
        std::any_of(pore_pressure.begin(),
                    pore_pressure.end(),
                    [](const double p) { return p != 0; }))
      forces.add_pore_pressure_force(pore_pressure, external, biot);
    const Point<dim> &body = solid.scene_of().body_force;
    for (std::size_t i = 0; i < n_owned; ++i)
      for (unsigned int d = 0; d < dim; ++d)
        external[dim * i + d] +=
          solid.volume[i] * body[d] + bcs.traction_force[dim * i + d];

    // The load scale |r_0|: the residual of the prescribed displacements
    // alone. It bypasses residual()'s cache, which should keep the force at
    // the solver's u. The force is linear in u, so with every prescribed
    // value zero (fixed sides) the internal part is zero and no bond loop
    // is needed.
    std::vector<double> u_prescribed(u.size(), 0.), force;
    for (std::size_t k = 0; k < u.size(); ++k)
      if (bcs.constrained[k])
        u_prescribed[k] = u[k];
    if (hanging)
      set_owned(u_prescribed);
    const bool any_prescribed = std::any_of(u_prescribed.begin(),
                                            u_prescribed.end(),
                                            [](double v) { return v != 0; });
    force.assign(external.size(), 0.);
    // (A local decision: u holds the halo's prescribed values too.)
    if (any_prescribed)
      {
        const auto scope = section(timer_output, "solid: force evaluation");
        std::vector<double> theta;
        forces.dilatation(u_prescribed, theta);
        forces.internal_force(u_prescribed, theta, force);
      }
    // The parts of r_0 may cancel to round-off (a uniform pore pressure
    // on fixed sides: the rows of a hanging vertex's parents cancel only
    // once condensed); a solve cannot cut that round-off by the tolerance,
    // so |r_0| is taken no smaller than the parts' round-off over it.
    double parts2 = 0;
    for (std::size_t k = 0; k < force.size(); ++k)
      if (!is_frozen_column[k]) // a hanging row's parts count
        parts2 += force[k] * force[k] + external[k] * external[k];
    for (std::size_t k = 0; k < force.size(); ++k)
      force[k] += external[k];
    condense(force);
    double norm2 = 0;
    for (std::size_t k = 0; k < force.size(); ++k)
      if (!is_frozen[k])
        norm2 += force[k] * force[k];
    const auto   comm = solid.communicator();
    const double round_off =
      1e-13 * std::sqrt(Utilities::MPI::sum(parts2, comm));
    return std::max(std::sqrt(Utilities::MPI::sum(norm2, comm)),
                    round_off / prm.solid.residual_tolerance);
  }

  template <int dim>
  typename QuasiStaticSolver<dim>::Report
  QuasiStaticSolver<dim>::solve_once(const unsigned int step,
                                     const double       t,
                                     const double       reduction)
  {
    last_step          = step;
    last_time          = t;
    const double scale = update_loads(t);
    Report       report;
    report.solves = 1;
    if (!(scale > 0))
      {
        if (!std::isfinite(scale))
          throw NumericalError("solid, step " + std::to_string(step) +
                               ", t = " + std::to_string(t) +
                               ": the load is not finite (pore pressure, "
                               "body force or prescribed values).");
        for (std::size_t k = 0; k < u.size(); ++k)
          if (!bcs.constrained[k])
            u[k] = 0; // nothing loads the solid
        if (bcs.has_force_plate())
          balance_force_plate(report, step, t);
        return report;
      }
    if (newton)
      {
        const auto result        = newton->solve(u, scale, step, t, reduction);
        report.iterations        = result.iterations;
        report.linear_iterations = result.linear_iterations;
        report.multigrid_setups  = result.multigrid_setups;
        report.residual          = result.residual / scale;
      }
    else
      {
        const auto result = adr->solve(u, scale, step, t);
        report.iterations = result.iterations;
        report.residual   = result.residual / scale;
      }
    if (bcs.has_force_plate())
      balance_force_plate(report, step, t);
    else if (bcs.has_plate())
      measure_plate_reaction();
    return report;
  }

  template <int dim>
  void
  QuasiStaticSolver<dim>::set_plate_displacement(const double U)
  {
    bcs.set_plate_displacement(U);
    for (std::size_t k = 0; k < u.size(); ++k)
      if (bcs.plate_direction[k] != 0)
        u[k] = bcs.value[k];
  }

  template <int dim>
  double
  QuasiStaticSolver<dim>::measure_plate_reaction(
    const std::vector<double> &extra_force)
  {
    std::vector<double> r;
    residual(u, r); // brings cached_force to u
    std::vector<double> force(cached_force.size());
    for (std::size_t k = 0; k < force.size(); ++k)
      force[k] = cached_force[k] + external[k] +
                 (extra_force.empty() ? 0. : extra_force[k]);
    last_plate_reaction = bcs.plate_reaction(force);
    return last_plate_reaction;
  }

  template <int dim>
  void
  QuasiStaticSolver<dim>::balance_force_plate(Report            &report,
                                              const unsigned int step,
                                              const double       t)
  {
    if (plate_revision != tangent_revision_count)
      {
        // The unit response: the plate's components at 1, every other
        // prescribed value and every load 0.
        const auto scope = section(timer_output, "solid: plate response");
        std::vector<double> loads(external.size(), 0.), r;
        std::swap(external, loads);
        plate_response      = bcs.plate_direction;
        const double scale  = residual(plate_response, r);
        const auto   result = newton ?
                                newton->solve(plate_response, scale, step, t) :
                                adr->solve(plate_response, scale, step, t);
        report.iterations += result.iterations;
        report.linear_iterations += result.linear_iterations;
        report.multigrid_setups += result.multigrid_setups;
        residual(plate_response, r);
        plate_stiffness = bcs.plate_reaction(cached_force);
        std::swap(external, loads);
        plate_revision = tangent_revision_count;
        if (!(plate_stiffness > 0))
          throw NumericalError("solid, step " + std::to_string(step) +
                               ", t = " + std::to_string(t) +
                               ": the rigid plate's stiffness is " +
                               std::to_string(plate_stiffness) +
                               " (nothing holds the body against the plate).");
      }
    const double dU =
      (bcs.plate_load(t) - measure_plate_reaction()) / plate_stiffness;
    for (std::size_t k = 0; k < u.size(); ++k)
      u[k] += dU * plate_response[k];
    bcs.set_plate_displacement(bcs.plate_displacement() + dU);
    measure_plate_reaction();
  }

  template <int dim>
  typename QuasiStaticSolver<dim>::Report
  QuasiStaticSolver<dim>::solve_without_breaking(const unsigned int step,
                                                 const double       t,
                                                 const double       reduction)
  {
    Report report       = solve_once(step, t, reduction);
    report.frozen_nodes = n_frozen_nodes;
    return report;
  }

  template <int dim>
  typename QuasiStaticSolver<dim>::CascadeRound
  QuasiStaticSolver<dim>::break_bonds()
  {
    CascadeRound round;
    {
      const auto scope   = section(timer_output, "solid: bond breaking");
      round.bonds_broken = solid.break_bonds(u, s_c);
    }
    if (round.bonds_broken > 0)
      {
        forces.update_broken_bonds();
        // Before the growth, which looks at it, and the frozen nodes.
        solid.update_damage();
      }
    if (growth)
      {
        const auto scope     = section(timer_output, "solid: PD zone growth");
        round.nodes_switched = growth->grow(u, last_step, last_time);
        if (round.nodes_switched > 0)
          {
            forces.update_peridynamic_nodes();
            n_switched_nodes += round.nodes_switched;
            ++zone_revision_count;
          }
      }
    if (round.changed())
      {
        cache_valid = false;
        ++tangent_revision_count;
        const auto scope = section(timer_output, "solid: detached nodes");
        update_frozen();
      }
    return round;
  }

  template <int dim>
  typename QuasiStaticSolver<dim>::Report
  QuasiStaticSolver<dim>::solve(const unsigned int step, const double t)
  {
    Report total;
    for (unsigned int round = 0;; ++round)
      {
        const Report once = solve_once(step, t);
        total.solves += once.solves;
        total.iterations += once.iterations;
        total.linear_iterations += once.linear_iterations;
        total.multigrid_setups += once.multigrid_setups;
        total.residual     = once.residual;
        const auto changes = break_bonds();
        total.bonds_broken += changes.bonds_broken;
        if (!changes.changed())
          break;
        if (round + 1 >= prm.solid.max_cascade_rounds)
          {
            total.cascade_capped = true;
            break;
          }
      }
    // break_bonds() has brought the damage up to date after each round.
    total.frozen_nodes = n_frozen_nodes;
    return total;
  }

  template <int dim>
  void
  QuasiStaticSolver<dim>::serialize(Checkpoint<dim> &checkpoint)
  {
    solid.serialize(checkpoint);
    if (growth)
      {
        auto boxes = growth->grown_boxes();
        checkpoint.boxes("solid/grown boxes", boxes);
        checkpoint.value("solid/switched nodes", n_switched_nodes);
        if (!checkpoint.saving())
          {
            growth->restore(boxes);
            forces.update_peridynamic_nodes();
          }
      }
    solid.serialize_owned(checkpoint, "solid/displacement", dim, u);
    solid.serialize_owned(checkpoint, "solid/pore pressure", 1, pore_pressure);
    std::vector<BiotCoefficients> coefficients{biot};
    checkpoint.records("solid/Biot coefficients", coefficients);
    biot         = coefficients.at(0);
    double plate = bcs.plate_displacement();
    checkpoint.value("solid/plate displacement", plate);
    checkpoint.value("solid/plate reaction", last_plate_reaction);
    checkpoint.value("solid/last step", last_step);
    checkpoint.value("solid/last time", last_time);
    if (checkpoint.saving())
      return;
    bcs.set_plate_displacement(plate);
    set_owned(u);
    solid.halo_exchange().update(pore_pressure, 1);
    forces.update_broken_bonds();
    cache_valid = false;
    ++tangent_revision_count;
    update_frozen();
  }

  template <int dim>
  void
  QuasiStaticSolver<dim>::displacement_change(
    const std::vector<double>     &u_old,
    TrilinosWrappers::MPI::Vector &du) const
  {
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        du[dim * solid.global_index[i] + d] =
          u[dim * i + d] - u_old[dim * i + d];
    du.compress(VectorOperation::insert);
  }

  template <int dim>
  void
  QuasiStaticSolver<dim>::whole_displacement(
    TrilinosWrappers::MPI::Vector &whole) const
  {
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      for (unsigned int d = 0; d < dim; ++d)
        whole[dim * solid.global_index[i] + d] = u[dim * i + d];
    whole.compress(VectorOperation::insert);
  }

  template class QuasiStaticSolver<2>;
  template class QuasiStaticSolver<3>;
} // namespace hfpd
