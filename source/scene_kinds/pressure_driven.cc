// @sect3{The pressure-driven scene kind (paper Sect. 4.3)}
//
// The crack pressure p_c(t) is prescribed on the nodes of the
// fracture-zone elements. Each step: the Darcy solve with that pressure
// (the fluid seeps into the rock), then the quasi-static solid under the
// nodal pore pressure, breaking bonds until none breaks; the driver then
// maps damage to zones and properties for the next step. As the crack
// grows its new fracture-zone nodes receive p_c too. The coupling is
// one-way (the paper's Sect. 4.3): the skeleton's strain rate does not
// enter the flow, unless 'Pressure driven/Two-way coupling = true', which
// runs the step through FlowSolidCoupling as the fluid-driven
// scene does.
#include <hfpd/coupled/flow_solid_coupling.h>
#include <hfpd/coupling/fracture_zone_cluster.h>
#include <hfpd/scene_kinds/scene_kind.h>

#include <iomanip>
#include <memory>

namespace hfpd
{
  namespace
  {
    template <int dim>
    class PressureDriven : public SceneKind<dim>
    {
    public:
      PressureDriven(const Parameters &prm)
        : prm(prm)
      {}

      void
      check_scene(const Scene<dim> &scene) const override
      {
        if (scene.initial_cracks.empty() &&
            scene.initial_planar_cracks.empty() && scene.holes.empty())
          throw InputError("Scene/Kind = pressure driven: the crack pressure "
                           "acts on an initial crack or a hole, but "
                           "'Cracks/Initial cracks', 'Initial planar cracks' "
                           "and 'Geometry/Holes' are empty.");
      }

      bool
      needs_solid() const override
      {
        return true;
      }

      /// One way, the solid's solves are QuasiStaticSolver::solve()'s; the
      /// two-way coupling iterates its own solid solves.
      bool
      accepts_force_plate() const override
      {
        return !prm.pressure_driven.two_way;
      }

      void
      setup(SceneFields<dim> &f) override
      {
        fields = &f;
        if (prm.pressure_driven.two_way)
          staggered = std::make_unique<FlowSolidCoupling<dim>>(f.flow,
                                                               *f.quasi_static,
                                                               prm);
      }

      std::vector<std::string>
      statistics_columns() const override
      {
        std::vector<std::string> columns = {"crack_pressure",
                                            "solid_solves",
                                            "solid_iterations",
                                            "solid_cg_iterations",
                                            "bonds_broken",
                                            "frozen_nodes",
                                            "fracture_zone_x_min",
                                            "fracture_zone_x_max"};
        if (prm.solid.reuses_multigrid())
          insert_column_after(columns,
                              "solid_cg_iterations",
                              std::string("solid_multigrid_setups"));
        return columns;
      }

      StepResult<dim>
      advance(const double       time,
              const double       dt,
              const unsigned int step,
              const bool         properties_changed) override
      {
        update_crack_nodes();
        StepResult<dim> result;
        if (staggered)
          {
            // Two-way: the flow also sees the skeleton's volume change.
            TimerOutput::Scope t(fields->timer,
                                 "staggered step (flow and solid)");
            const auto         both = staggered->advance(
              time, dt, fields->coupling, properties_changed, step);
            result.flow = both.flow;
            solid       = both.solid;
          }
        else
          {
            {
              TimerOutput::Scope t(fields->timer,
                                   "flow step (assembly and solve)");
              result.flow = fields->flow.advance(time,
                                                 dt,
                                                 fields->coupling,
                                                 properties_changed);
            }
            TimerOutput::Scope t(fields->timer,
                                 "solid (equilibrium and breaking)");
            fields->quasi_static->set_pore_pressure(
              fields->flow.pressure(),
              fields->quasi_static->rock_biot_coefficients());
            solid = fields->quasi_static->solve(step, time + dt);
          }
        result.bonds_broken   = solid.bonds_broken;
        result.cascade_capped = solid.cascade_capped;
        return result;
      }

      bool
      updates_properties() const override
      {
        return true;
      }

      /// Every step that breaks bonds is written: the growth happens in few.
      bool
      must_write(const StepResult<dim> &result) const override
      {
        return result.bonds_broken > 0;
      }

      std::vector<std::pair<std::string, double>>
      step_columns(const double time) override
      {
        const auto extent =
          FractureZoneCluster<dim>::x_extent(fields->tria,
                                             fields->coupling,
                                             fields->scene.dx);
        std::vector<std::pair<std::string, double>> columns = {
          {"crack_pressure", crack_pressure(time)},
          {"solid_solves", double(solid.solves)},
          {"solid_iterations", double(solid.iterations)},
          {"solid_cg_iterations", double(solid.linear_iterations)},
          {"bonds_broken", double(solid.bonds_broken)},
          {"frozen_nodes", double(solid.frozen_nodes)},
          {"fracture_zone_x_min", extent.first},
          {"fracture_zone_x_max", extent.second}};
        if (prm.solid.reuses_multigrid())
          insert_column_after(
            columns,
            "solid_cg_iterations",
            std::pair<std::string, double>{"solid_multigrid_setups",
                                           solid.multigrid_setups});
        return columns;
      }

      void
      print_progress(ConditionalOStream &out,
                     const unsigned int  step,
                     const double        time,
                     const StepResult<dim> &) const override
      {
        out << "step " << std::setw(6) << step << "  t = " << std::scientific
            << std::setprecision(4) << time
            << " s  p_c = " << std::setprecision(4) << crack_pressure(time)
            << " Pa  solid: " << solid.solves << " solve(s), "
            << solid.iterations << " it, CG " << solid.linear_iterations
            << ", bonds broken " << solid.bonds_broken << std::endl;
      }

      void
      serialize(Checkpoint<dim> &checkpoint) override
      {
        if (staggered)
          staggered->serialize(checkpoint);
      }

    private:
      double
      crack_pressure(const double t) const
      {
        return fields->scene.crack_pressure->value(Point<1>(t));
      }

      /// Prescribe the crack pressure on the DoFs of the fracture-zone
      /// cells and of the cells the initial cracks run through: at a
      /// notch's ends the nodes have only about half the damage of the
      /// nodes along it (only the bonds towards the notch are cut), so the
      /// end cells fall into the transition zone, and the pressurised notch
      /// would be one cell shorter at each end than the notch itself (on
      /// mesh 1 of Ex. 3, 0.08 m instead of 0.10 m). A hole's fluid is at
      /// the crack pressure too: the cells with a vertex inside it, whose
      /// other vertices are the wall's nodes.
      void
      update_crack_nodes()
      {
        const auto &dof_handler = fields->flow.dof_handler();
        std::vector<types::global_dof_index> nodes,
          dofs(dof_handler.get_fe().n_dofs_per_cell());
        const auto on_initial_crack = [&](const auto &cell) {
          // A crack through the cell cuts one of its diagonals (vertices
          // 0-3 and 1-2 in deal.II's numbering).
          for (const auto &crack : fields->scene.initial_cracks)
            for (const auto &[a, b] :
                 {std::pair<unsigned, unsigned>{0, 3}, {1, 2}})
              if (crack.cuts(Point<2>(cell->vertex(a)[0], cell->vertex(a)[1]),
                             Point<2>(cell->vertex(b)[0], cell->vertex(b)[1])))
                return true;
          // A planar crack through a hexahedron cuts one of its four body
          // diagonals.
          if constexpr (dim == 3)
            for (const auto &crack : fields->scene.initial_planar_cracks)
              for (const auto &[a, b] : {std::pair<unsigned, unsigned>{0, 7},
                                         {1, 6},
                                         {2, 5},
                                         {3, 4}})
                if (crack.cuts(cell->vertex(a), cell->vertex(b)))
                  return true;
          return false;
        };
        const auto in_hole = [&](const auto &cell) {
          for (const auto &hole : fields->scene.holes)
            for (const unsigned int v : cell->vertex_indices())
              if (hole.contains(cell->vertex(v)))
                return true;
          return false;
        };
        for (const auto &cell : dof_handler.active_cell_iterators())
          if (!cell->is_artificial() &&
              (fields->coupling[cell->active_cell_index()].zone ==
                 Zone::fracture ||
               on_initial_crack(cell) || in_hole(cell)))
            {
              cell->get_dof_indices(dofs);
              nodes.insert(nodes.end(), dofs.begin(), dofs.end());
            }
        fields->flow.set_crack_nodes(nodes);
      }

      const Parameters                       &prm;
      SceneFields<dim>                       *fields = nullptr;
      std::unique_ptr<FlowSolidCoupling<dim>> staggered;
      typename QuasiStaticSolver<dim>::Report solid;
    };
  } // namespace

  HFPD_REGISTER_SCENE_KIND(
    PressureDriven,
    2,
    "pressure driven",
    "a prescribed crack pressure, the fluid seeping into the rock, and the "
    "quasi-static PD solid breaking bonds (paper Sect. 4.3).",
    nullptr)
} // namespace hfpd
