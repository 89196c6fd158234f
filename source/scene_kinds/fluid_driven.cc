// @sect3{The fluid-driven scene kind (paper Sect. 3.4.3, Ex. 5 and 6)}
//
// Injection at a point drives the crack. Each step follows the flow chart
// of the paper's Fig. 3: the pressure with the skeleton's volume change,
// the solid with bond breaking (FlowSolidCoupling: the paper's
// staggered step or the fixed-stress iteration), then, in the driver,
// damage, zones, aperture and permeability for the next step. Unlike the
// pressure-driven scene nothing is prescribed on the crack: its pressure
// is what the injected fluid makes.
#include <deal.II/base/bounding_box.h>

#include <hfpd/coupled/flow_solid_coupling.h>
#include <hfpd/coupled/fluid_driven_history.h>
#include <hfpd/coupling/crack_opening_volume.h>
#include <hfpd/coupling/fracture_zone_cluster.h>
#include <hfpd/elastic_moduli.h>
#include <hfpd/point_evaluator.h>
#include <hfpd/scene_kinds/scene_kind.h>

#include <algorithm>
#include <iomanip>
#include <limits>
#include <memory>
#include <set>

namespace hfpd
{
  namespace
  {
    template <int dim>
    class FluidDriven : public SceneKind<dim>
    {
    public:
      FluidDriven(const Parameters &prm)
        : prm(prm)
      {}

      void
      check_scene(const Scene<dim> &scene) const override
      {
        if (scene.sources.empty())
          throw InputError("Scene/Kind = fluid driven: injection drives the "
                           "crack, but 'Injection/Points' is empty; give at "
                           "least one point and its rate.");
        if (prm.fluid_driven.coupling_scheme == CouplingScheme::monolithic &&
            prm.solid.broken_bond_pressure == BrokenBondPressure::larger_end)
          throw InputError(
            "entry 'Fluid driven/Coupling scheme' = monolithic needs a pore "
            "force linear in the pressure, but 'Solid/Broken bond pressure' "
            "= larger end switches between the ends of a broken bond with "
            "the pressure; set 'Solid/Broken bond pressure = more damaged "
            "end'.");
      }

      bool
      needs_solid() const override
      {
        return true;
      }

      /// The crack mouth: the two points half a cell either side of the
      /// crack the injection point lies on (the first initial crack, or in
      /// 3D the first initial planar crack; a horizontal crack if there is
      /// none).
      void
      setup(SceneFields<dim> &f) override
      {
        fields    = &f;
        staggered = std::make_unique<FlowSolidCoupling<dim>>(f.flow,
                                                             *f.quasi_static,
                                                             prm);
        const auto       &scene = f.scene;
        const Point<dim> &x0    = scene.sources.front().location;
        mouth_normal[1]         = 1;
        if (!scene.initial_cracks.empty())
          {
            const auto  &c  = scene.initial_cracks.front();
            const double t  = c.length();
            mouth_normal[0] = -(c.b[1] - c.a[1]) / t;
            mouth_normal[1] = (c.b[0] - c.a[0]) / t;
          }
        // In 3D a planar crack's mouth opens along its normal.
        if (dim == 3 && !scene.initial_planar_cracks.empty())
          for (unsigned int d = 0; d < dim; ++d)
            mouth_normal[d] = scene.initial_planar_cracks.front().normal[d];
        injection_point =
          std::make_unique<PointEvaluator<dim>>(f.flow.dof_handler(),
                                                std::vector<Point<dim>>{x0});
        mouth_points = std::make_unique<PointEvaluator<dim>>(
          f.flow.dof_handler(),
          std::vector<Point<dim>>{x0 - 0.5 * scene.dx * mouth_normal,
                                  x0 + 0.5 * scene.dx * mouth_normal});
        history = std::make_unique<FluidDrivenHistory>(
          x0[0], scene.dx, dim == 2 ? "crack length" : "crack radius");
        // In 3D the crack's plane is sampled where it can break only: over
        // the PD zone and its growth margin (two cells to spare), not the
        // whole box (a graded 3D box would take 10^5 samples).
        BoundingBox<dim> sampled({scene.lower_left, scene.upper_right});
        if (dim == 3 && scene.is_hybrid())
          {
            Tensor<1, dim> spare;
            for (unsigned int d = 0; d < dim; ++d)
              spare[d] = 2 * scene.dx;
            const auto region = scene.growth_region();
            sampled           = BoundingBox<dim>(
              scene.widened(region[0].first, region[0].second, spare));
            for (const auto &[a, b] : region)
              sampled.merge_with(BoundingBox<dim>(scene.widened(a, b, spare)));
          }
        const auto &[low, high] = sampled.get_boundary_points();
        opening_volume          = std::make_unique<CrackOpeningVolume<dim>>(
          f.flow.dof_handler(), x0, mouth_normal, low, high, scene.dx);
      }

      /// Also the crack's volume balance: the crack's opening volume
      /// (CrackOpeningVolume, over the cluster's extent along the crack's line
      /// or in its plane, and one cell beyond) and the share of the volume
      /// injected so far (the driver's injected_volume) that is not in the
      /// crack, (V_inj - V_crack)/V_inj: what leaked off into the rock or was
      /// stored by compression, 0 for a sealed crack in a rigid-enough fluid.
      /// In 3D the crack's radius: that of the disc with the area the
      /// fracture and transition cells around the inlet cover in the crack's
      /// plane (crack_radius()).
      std::vector<std::string>
      statistics_columns() const override
      {
        std::vector<std::string> columns = {"injection_pressure",
                                            "crack_mouth_opening",
                                            "crack_length",
                                            "crack_cells",
                                            "crack_x_min",
                                            "crack_x_max",
                                            "crack_y_min",
                                            "crack_y_max",
                                            "max_aperture",
                                            "bonds_broken",
                                            "solid_solves",
                                            "solid_iterations",
                                            "solid_cg_iterations",
                                            "frozen_nodes",
                                            "skeleton_volume_change",
                                            "coupling_iterations"};
        if (dim == 3)
          columns.insert(columns.begin() + 3, "crack_radius");
        if (prm.solid.reuses_multigrid())
          insert_column_after(columns,
                              "solid_cg_iterations",
                              std::string("solid_multigrid_setups"));
        for (const char *c : {"crack_opening_volume", "crack_volume_balance"})
          columns.emplace_back(c);
        return columns;
      }

      StepResult<dim>
      advance(const double       time,
              const double       dt,
              const unsigned int step,
              const bool         properties_changed) override
      {
        TimerOutput::Scope t(fields->timer, "staggered step (flow and solid)");
        if (prm.fluid_driven.coupling_scheme == CouplingScheme::fixed_stress &&
            prm.fluid_driven.crack_compliance ==
              CrackCompliance::elastic_estimate)
          staggered->set_crack_compliance(crack_compliance());
        report = staggered->advance(
          time, dt, fields->coupling, properties_changed, step);
        injected_volume += report.flow.injected;
        StepResult<dim> result;
        result.flow           = report.flow;
        result.bonds_broken   = report.solid.bonds_broken;
        result.cascade_capped = report.solid.cascade_capped;
        return result;
      }

      bool
      updates_properties() const override
      {
        return true;
      }

      /// The crack as it is after the step: the injection pressure, the
      /// mouth opening, the fracture-zone cluster around the injection
      /// point, the largest node aperture.
      std::vector<std::pair<std::string, double>>
      step_columns(const double) override
      {
        state.injection_pressure =
          injection_point->evaluate(fields->flow.pressure())[0];
        // The displacement's components as Q1 fields, once for the mouth
        // opening and the crack's volume.
        std::vector<TrilinosWrappers::MPI::Vector> u;
        for (unsigned int d = 0; d < dim; ++d)
          u.push_back(fields->displacement_component(d));
        state.mouth_opening = 0;
        for (unsigned int d = 0; d < dim; ++d)
          {
            const auto at_mouth = mouth_points->evaluate(u[d]);
            state.mouth_opening +=
              (at_mouth[1] - at_mouth[0]) * mouth_normal[d];
          }
        cluster                   = cluster_around_inlet(Cluster::fracture);
        const double max_aperture = fields->node_aperture.size() ?
                                      fields->node_aperture.linfty_norm() :
                                      0.;
        std::vector<std::pair<std::string, double>> columns = {
          {"injection_pressure", state.injection_pressure},
          {"crack_mouth_opening", state.mouth_opening},
          {"crack_length", cluster.length},
          {"crack_cells", double(cluster.n_cells)},
          {"crack_x_min", cluster.lower[0]},
          {"crack_x_max", cluster.upper[0]},
          {"crack_y_min", cluster.lower[1]},
          {"crack_y_max", cluster.upper[1]},
          {"max_aperture", max_aperture},
          {"bonds_broken", double(report.solid.bonds_broken)},
          {"solid_solves", double(report.solid.solves)},
          {"solid_iterations", double(report.solid.iterations)},
          {"solid_cg_iterations", double(report.solid.linear_iterations)},
          {"frozen_nodes", double(report.solid.frozen_nodes)},
          {"skeleton_volume_change", report.flow.skeleton_change},
          {"coupling_iterations", double(report.coupling_iterations)}};
        if (dim == 3)
          {
            state.radius = crack_radius();
            columns.insert(columns.begin() + 3, {"crack_radius", state.radius});
          }
        if (prm.solid.reuses_multigrid())
          insert_column_after(
            columns,
            "solid_cg_iterations",
            std::pair<std::string, double>{"solid_multigrid_setups",
                                           report.solid.multigrid_setups});
        const double v = crack_volume(u);
        const double balance =
          injected_volume > 0 ? (injected_volume - v) / injected_volume : 0.;
        last_crack_volume    = v;
        balance_range.first  = std::min(balance_range.first, balance);
        balance_range.second = std::max(balance_range.second, balance);
        columns.emplace_back("crack_opening_volume", v);
        columns.emplace_back("crack_volume_balance", balance);
        return columns;
      }

      void
      after_step(const double time,
                 const StepResult<dim> &,
                 const double balance_error,
                 const bool   sample_time) override
      {
        history->record({time,
                         state.injection_pressure,
                         state.mouth_opening,
                         dim == 2 ? cluster.length : state.radius,
                         cluster.lower[0],
                         cluster.upper[0],
                         static_cast<unsigned int>(report.solid.bonds_broken),
                         report.coupling_iterations,
                         balance_error},
                        sample_time);
      }

      void
      print_progress(ConditionalOStream &out,
                     const unsigned int  step,
                     const double        time,
                     const StepResult<dim> &) const override
      {
        out << "step " << std::setw(6) << step << "  t = " << std::scientific
            << std::setprecision(4) << time
            << " s  p_inj = " << state.injection_pressure << " Pa  CMOD "
            << state.mouth_opening << " m  crack " << std::fixed
            << std::setprecision(3) << cluster.length << " m  CG "
            << report.flow.linear_iterations << "/"
            << report.solid.linear_iterations << "  coupling it "
            << report.coupling_iterations << "  bonds broken "
            << report.solid.bonds_broken << std::endl;
      }

      /// The iteration counts depend on the partition (the inexact solves'
      /// paths); quiet runs, the tests, print the results only.
      void
      print_summary(ConditionalOStream &out) const override
      {
        history->print(out, prm.output.screen != ScreenOutput::quiet);
        // Per unit thickness in 2D.
        const char *volume_unit = dim == 2 ? " m^2" : " m^3";
        out << "  crack volume: (V_inj - V_crack)/V_inj from "
            << std::setprecision(4) << balance_range.first << " to "
            << balance_range.second
            << " over the steps; last step V_inj = " << injected_volume
            << volume_unit << ", V_crack = " << last_crack_volume << volume_unit
            << std::endl;
      }

      void
      serialize(Checkpoint<dim> &checkpoint) override
      {
        staggered->serialize(checkpoint);
        history->serialize(checkpoint);
        checkpoint.value("fluid driven/injected volume", injected_volume);
        checkpoint.value("fluid driven/crack volume", last_crack_volume);
        checkpoint.value("fluid driven/balance min", balance_range.first);
        checkpoint.value("fluid driven/balance max", balance_range.second);
      }

    private:
      /// The opening volume over the cluster's extent along the crack's
      /// line, one cell beyond each end, from the displacement's components
      /// @p u; 0 without a cluster.
      double
      crack_volume(const std::vector<TrilinosWrappers::MPI::Vector> &u) const
      {
        if (cluster.n_cells == 0)
          return 0.;
        const double                                  dx = fields->scene.dx;
        typename CrackOpeningVolume<dim>::Coordinates lower, upper;
        lower.fill(std::numeric_limits<double>::max());
        upper.fill(-std::numeric_limits<double>::max());
        const BoundingBox<dim> box({cluster.lower, cluster.upper});
        for (const unsigned int c : GeometryInfo<dim>::vertex_indices())
          {
            const auto s = opening_volume->coordinates(box.vertex(c));
            for (unsigned int j = 0; j + 1 < dim; ++j)
              {
                lower[j] = std::min(lower[j], s[j] - dx);
                upper[j] = std::max(upper[j], s[j] + dx);
              }
          }
        return opening_volume->volume(u, lower, upper);
      }

      using Cluster = typename FractureZoneCluster<dim>::Cells;

      /// The cluster of @p cells around the injection point, in the zones
      /// as they are now.
      FractureZoneCluster<dim>
      cluster_around_inlet(const Cluster cells) const
      {
        const auto &scene = fields->scene;
        return FractureZoneCluster<dim>::around(scene.sources.front().location,
                                                fields->tria,
                                                fields->coupling,
                                                scene.lower_left,
                                                scene.dx,
                                                cells);
      }

      /// The crack's opening volume per unit pressure over its fracture
      /// cells' volume, from the cluster around the injection point at the
      /// step's start (not the last step's, so that a resumed run takes the
      /// same): the fixed-stress storage's crack share. A penny of radius R
      /// (3D) or a plane crack of half-length l (2D) in an unbounded body,
      /// dV/dp = 16 R^3/(3 E') or 2 pi l^2/E'.
      double
      crack_compliance() const
      {
        const auto &scene    = fields->scene;
        const auto  fracture = cluster_around_inlet(Cluster::crack);
        if (fracture.n_cells == 0)
          return 0.;
        const double E_prime = plane_strain_modulus(prm.material);
        double       dV_dp;
        if (dim == 3)
          dV_dp = 16 * std::pow(crack_radius(), 3) / (3 * E_prime);
        else
          dV_dp = 2 * numbers::PI * std::pow(fracture.length / 2, 2) / E_prime;
        return dV_dp / (fracture.n_cells * std::pow(scene.dx, dim));
      }

      /// sqrt(A / pi), A the area of the crack's plane under the cluster of
      /// fracture and transition cells around the injection point (at its
      /// front half the crossing bonds are broken: FractureZoneCluster): their
      /// centres projected on it, one dx^2 per distinct cell column (binned
      /// from the first centre, so that round-off cannot split a column).
      double
      crack_radius() const
      {
        const auto &scene = fields->scene;
        const auto  damaged =
          cluster_around_inlet(Cluster::fracture_and_transition);
        if (damaged.centres.empty())
          return 0.;
        const double dx    = scene.dx;
        const auto   first = opening_volume->coordinates(damaged.centres[0]);
        std::set<std::array<long, dim - 1>> columns;
        for (const auto &x : damaged.centres)
          {
            const auto                s = opening_volume->coordinates(x);
            std::array<long, dim - 1> key;
            for (unsigned int j = 0; j + 1 < dim; ++j)
              key[j] = std::lround((s[j] - first[j]) / dx);
            columns.insert(key);
          }
        return std::sqrt(columns.size() * dx * dx / numbers::PI);
      }

      const Parameters                       &prm;
      SceneFields<dim>                       *fields = nullptr;
      std::unique_ptr<FlowSolidCoupling<dim>> staggered;
      typename FlowSolidCoupling<dim>::Report report;
      std::unique_ptr<PointEvaluator<dim>>    injection_point, mouth_points;
      Tensor<1, dim>                          mouth_normal;
      std::unique_ptr<FluidDrivenHistory>     history;
      struct
      {
        double injection_pressure = 0, mouth_opening = 0, radius = 0;
      } state;
      FractureZoneCluster<dim>                 cluster;
      std::unique_ptr<CrackOpeningVolume<dim>> opening_volume;
      double                                   injected_volume   = 0;
      double                                   last_crack_volume = 0;
      std::pair<double, double>                balance_range     = {
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max()};
    };
  } // namespace

  HFPD_REGISTER_SCENE_KIND(
    FluidDriven,
    3,
    "fluid driven",
    "injection drives the crack; the staggered scheme of paper Sect. 3.4.3 "
    "(the flow step with the skeleton's volume change, then the solid with "
    "bond breaking, then damage, zones and aperture).",
    nullptr)
} // namespace hfpd
