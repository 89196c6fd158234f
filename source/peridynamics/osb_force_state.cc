#include <deal.II/base/mpi.h>
#include <deal.II/base/parallel.h>

#include <hfpd/peridynamics/finite_element_rows.h>
#include <hfpd/peridynamics/osb_bond_kernels.h>
#include <hfpd/peridynamics/osb_force_state.h>
#include <hfpd/peridynamics/tangent_row_blocks.h>

namespace hfpd
{
  namespace
  {
    double
    shear_modulus(const double E, const double nu)
    {
      return E / (2 * (1 + nu));
    }

    // c of the force state: 2 (lambda - mu) in plane strain, 3 kappa - 5 mu
    // in 3D, with lambda and kappa of the 3D material.
    double
    dilatation_coefficient(const int dim, const double E, const double nu)
    {
      const double mu = shear_modulus(E, nu);
      if (dim == 2)
        return 2 * (E * nu / ((1 + nu) * (1 - 2 * nu)) - mu);
      return E / (1 - 2 * nu) - 5 * mu;
    }
  } // namespace

  template <int dim>
  OsbForceState<dim>::OsbForceState(const PeridynamicSolid<dim> &solid,
                                    const double                 E,
                                    const double                 nu)
    : b((dim == 2 ? 8 : 15) * shear_modulus(E, nu))
    , c(dilatation_coefficient(dim, E, nu))
    , d(dim)
    , solid(solid)
    , youngs_modulus(E)
    , poissons_ratio(nu)
  {
    const auto &bonds = solid.families();
    m.assign(solid.n_family_nodes(), 0.);
    for (std::size_t i = 0; i < m.size(); ++i)
      for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
        {
          const double length = solid.bond_length(i, k);
          m[i] += bonds.weighted_volume[k] * length * length;
        }
    inv_m.resize(m.size());
    for (std::size_t i = 0; i < m.size(); ++i)
      inv_m[i] = m[i] > 0 ? 1. / m[i] : 0.;
    layout.reinit(bonds, solid.n_owned_nodes());
    using Record = osb_bond_kernels::Record<dim>;
    records.resize(Record::size * solid.n_local_nodes(), 0.);
    for (std::size_t i = 0; i < solid.n_local_nodes(); ++i)
      for (unsigned int e = 0; e < dim; ++e)
        records[Record::size * i + Record::position + e] = solid.position[i][e];
    update_peridynamic_nodes();
    update_broken_bonds();
  }

  // The normal force on a hole's wall under a unit pressure in it: the sum
  // over the wall's owned nodes of their bonds through the hole (the pore
  // force below with p = 1 on those bonds), along the wall's normal.
  template <int dim>
  void
  OsbForceState<dim>::calibrate_hole_loads()
  {
    const auto &scene = solid.scene_of();
    const auto &holes = scene.holes;
    hole_load.assign(holes.size(), 1.);
    hole_scale.assign(holes.size(), 1.);
    if (holes.empty())
      return;
    const auto         &bonds = solid.families();
    const auto         &x     = solid.position;
    std::vector<double> load(holes.size(), 0.);
    for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
      if (solid.peridynamic[i])
        for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
          {
            const std::uint8_t cut = bonds.broken[k];
            if (cut < 2 || holes[cut - 2].contains(x[i]))
              continue;
            const auto          &hole   = holes[cut - 2];
            const std::size_t    j      = bonds.neighbour[k];
            const Tensor<1, dim> normal = hole.radial(x[i]);
            load[cut - 2] += -d * solid.volume[i] * bonds.weighted_volume[k] *
                             (inv_m[i] + inv_m[j]) * ((x[j] - x[i]) * normal) /
                             normal.norm();
          }
    Utilities::MPI::sum(load, solid.communicator(), load);
    for (unsigned int h = 0; h < holes.size(); ++h)
      if (load[h] > 0)
        {
          hole_load[h] =
            load[h] / holes[h].wall_area(scene.lower_left, scene.upper_right);
          if (scene.hole_load_correction)
            hole_scale[h] = 1 / hole_load[h];
        }
  }

  template <int dim>
  void
  OsbForceState<dim>::update_peridynamic_nodes()
  {
    if (solid.has_finite_element_nodes())
      fe_rows = std::make_shared<FiniteElementRows<dim>>(solid,
                                                         youngs_modulus,
                                                         poissons_ratio);
    // A growing zone takes in a hole of its margin before the first solve:
    // only then do the wall's nodes carry their bonds' load.
    calibrate_hole_loads();
  }

  template <int dim>
  void
  OsbForceState<dim>::update_broken_bonds()
  {
    const auto         &bonds = solid.families();
    std::vector<double> weight(bonds.n_bonds()), stiffness(bonds.n_bonds());
    for (std::size_t i = 0; i < bonds.n_nodes(); ++i)
      for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
        {
          const double      intact = bonds.broken[k] ? 0. : 1.;
          const double      length = solid.bond_length(i, k);
          const std::size_t j      = bonds.neighbour[k];
          weight[k]                = intact * bonds.weighted_volume[k];
          // Grouped as the force loop once multiplied them, so that its
          // sums keep their bits.
          stiffness[k] =
            b * (inv_m[i] + inv_m[j]) *
            (intact * bonds.weighted_volume[k] / (length * length));
        }
    intact_weight    = layout.sliced(bonds, weight);
    intact_stiffness = layout.sliced(bonds, stiffness);
  }

  template <int dim>
  void
  OsbForceState<dim>::fill_records(const std::vector<double> &u,
                                   const std::vector<double> *theta_m) const
  {
    using Record        = osb_bond_kernels::Record<dim>;
    const std::size_t n = std::min(solid.n_local_nodes(), u.size() / dim);
    for (std::size_t i = 0; i < n; ++i)
      for (unsigned int e = 0; e < dim; ++e)
        records[Record::size * i + Record::displacement + e] = u[dim * i + e];
    if (Record::has_theta_over_m && theta_m)
      for (std::size_t i = 0; i < theta_m->size(); ++i)
        records[Record::size * i + Record::theta_over_m % Record::size] =
          (*theta_m)[i];
  }

  // The bond loops run over chunks of the sliced layout in node order; the
  // neighbours' records are close by in memory because the nodes are in
  // cell (z-curve) order.
  template <int dim>
  void
  OsbForceState<dim>::dilatation(const std::vector<double> &u,
                                 std::vector<double>       &theta) const
  {
    theta.resize(solid.n_family_nodes());
    fill_records(u);
    const osb_bond_kernels::Bonds kernel_bonds{layout,
                                               records.data(),
                                               intact_weight.data(),
                                               nullptr};
    parallel::apply_to_subranges(
      0,
      layout.n_chunks(),
      [&](const std::size_t begin, const std::size_t end) {
        osb_bond_kernels::dilatation<dim>(
          kernel_bonds, begin, end, inv_m.data(), d, theta.data());
      },
      2000 / SlicedBondLayout::width);
  }

  template <int dim>
  void
  OsbForceState<dim>::internal_force(const std::vector<double> &u,
                                     const std::vector<double> &theta,
                                     std::vector<double>       &force) const
  {
    force.resize(dim * solid.n_owned_nodes());
    theta_over_m.resize(theta.size());
    for (std::size_t i = 0; i < theta.size(); ++i)
      theta_over_m[i] = theta[i] * inv_m[i];
    fill_records(u, &theta_over_m);
    const osb_bond_kernels::Bonds kernel_bonds{layout,
                                               records.data(),
                                               intact_weight.data(),
                                               theta_over_m.data()};
    parallel::apply_to_subranges(
      0,
      layout.n_owned_chunks(),
      [&](const std::size_t begin, const std::size_t end) {
        osb_bond_kernels::internal_force<dim>(kernel_bonds,
                                              begin,
                                              end,
                                              intact_stiffness.data(),
                                              c,
                                              solid.volume.data(),
                                              solid.peridynamic.data(),
                                              force.data());
      },
      2000 / SlicedBondLayout::width);
    if (fe_rows)
      fe_rows->set_internal_force(u, force);
  }

  template <int dim>
  void
  OsbForceState<dim>::add_pore_pressure_force(
    const std::vector<double> &p,
    std::vector<double>       &force,
    const BiotCoefficients    &biot) const
  {
    const auto       &bonds   = solid.families();
    const auto       &x       = solid.position;
    const auto       &V       = solid.volume;
    const std::size_t n_owned = solid.n_owned_nodes();
    parallel::apply_to_subranges(
      0,
      n_owned,
      [&](const std::size_t begin, const std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
          {
            if (!solid.peridynamic[i])
              continue; // fe_rows below
            double f[dim] = {};
            // All bonds, broken or not (physics.md section 1).
            for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
              {
                const std::size_t j = bonds.neighbour[k];
                // A broken bond runs through the crack: the fluid there
                // pushes on both of its ends with the crack pressure.
                double crack = 0;
                if (bonds.broken[k])
                  {
                    const double share = crack_share(i, j, p, biot);
                    crack = biot.broken * broken_bond_scale(bonds.broken[k]) *
                            (share * p[i] + (1 - share) * p[j]);
                  }
                const double p_i = bonds.broken[k] ? crack : biot.intact * p[i];
                const double p_j = bonds.broken[k] ? crack : biot.intact * p[j];
                const double s =
                  bonds.weighted_volume[k] * (p_i / m[i] + p_j / m[j]);
                for (unsigned int e = 0; e < dim; ++e)
                  f[e] += s * (x[j][e] - x[i][e]);
              }
            for (unsigned int e = 0; e < dim; ++e)
              force[dim * i + e] -= d * V[i] * f[e];
          }
      },
      2000);
    if (fe_rows)
      fe_rows->add_pore_pressure_force(p, biot.intact, force);
  }

  // The same sum as add_pore_pressure_force(), differentiated: bond k of i
  // adds -d V_i alpha w V_k xi/m_i to column i and -d V_i alpha w V_k xi/m_j
  // to column j (both to the crack's, crack_share(), when it is broken).
  template <int dim>
  void
  OsbForceState<dim>::pore_pressure_row(const std::size_t          i,
                                        const std::vector<double> &p,
                                        std::vector<std::int32_t> &columns,
                                        std::vector<double>       &values,
                                        const BiotCoefficients    &biot) const
  {
    if (!solid.peridynamic[i])
      return fe_rows->pore_pressure_row(i, biot.intact, columns, values);
    const auto &bonds = solid.families();
    const auto &x     = solid.position;
    const auto  n     = bonds.offsets[i + 1] - bonds.offsets[i];
    columns.assign(1 + n, static_cast<std::int32_t>(i));
    values.assign(dim * (1 + n), 0.);
    const double scale = -d * solid.volume[i];
    for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
      {
        const std::size_t j   = bonds.neighbour[k];
        const auto        col = 1 + (k - bonds.offsets[i]);
        columns[col]          = static_cast<std::int32_t>(j);
        const double w_V      = bonds.weighted_volume[k];
        // Coefficients of p_i and p_j in this bond's term.
        double on_i = biot.intact * w_V / m[i], on_j = biot.intact * w_V / m[j];
        if (bonds.broken[k])
          {
            const double both = biot.broken *
                                broken_bond_scale(bonds.broken[k]) *
                                (w_V / m[i] + w_V / m[j]);
            const double share = crack_share(i, j, p, biot);
            on_i               = share * both;
            on_j               = (1 - share) * both;
          }
        for (unsigned int e = 0; e < dim; ++e)
          {
            const double xi = x[j][e] - x[i][e];
            values[e] += scale * on_i * xi;
            values[dim * col + e] += scale * on_j * xi;
          }
      }
  }

  template <int dim>
  void
  OsbForceState<dim>::tangent_pattern(const std::size_t          i,
                                      std::vector<std::int32_t> &columns,
                                      std::vector<std::int32_t> &slot,
                                      const bool with_dilatation) const
  {
    if (!solid.peridynamic[i])
      {
        std::vector<double> blocks;
        return fe_rows->tangent_row(i, columns, blocks, slot);
      }
    const auto &bonds = solid.families();
    columns.clear();
    const auto add = [&](const std::int32_t k) {
      if (slot[k] < 0)
        {
          slot[k] = columns.size();
          columns.push_back(k);
        }
    };
    add(i);
    for (auto a = bonds.offsets[i]; a < bonds.offsets[i + 1]; ++a)
      {
        const std::size_t j = bonds.neighbour[a];
        add(j);
        if (with_dilatation)
          for (auto b2 = bonds.offsets[j]; b2 < bonds.offsets[j + 1]; ++b2)
            add(bonds.neighbour[b2]);
      }
    for (const auto k : columns)
      slot[k] = -1;
  }

  // K = -dF/du. With the bond part B_ij = V_i w V_j b (1/m_i + 1/m_j)
  // xi (x) xi/|xi|^2 and F^theta_i = sum_n v_in theta_n, where
  // v_ii = V_i c g_i/m_i (g_i = sum_j mu_ij w V_j xi_ij),
  // v_ij = V_i c mu_ij w V_j xi_ij/m_j, and the dilatation's gradient
  // d theta_n/d u_k = (d/m_n) mu_nk w V_k xi_nk, d theta_n/d u_n =
  // -(d/m_n) g_n: K_ij -= B_ij, K_ii += B_ij, K_ik -= v_in (x) dtheta_n/du_k.
  template <int dim>
  void
  OsbForceState<dim>::tangent_row(const std::size_t          i,
                                  std::vector<std::int32_t> &columns,
                                  std::vector<double>       &blocks,
                                  std::vector<std::int32_t> &slot,
                                  const bool with_dilatation) const
  {
    if (!solid.peridynamic[i])
      return fe_rows->tangent_row(i, columns, blocks, slot);
    const auto           &bonds = solid.families();
    const auto           &x     = solid.position;
    const double          Vi    = solid.volume[i];
    TangentRowBlocks<dim> block(columns, blocks, slot);
    // K_ik -= v (x) grad theta_n(k), over the family of n.
    const auto subtract_dilatation = [&](const std::size_t n,
                                         const double(&v)[dim]) {
      double       g[dim] = {};
      const double f      = d / m[n];
      for (auto a = bonds.offsets[n]; a < bonds.offsets[n + 1]; ++a)
        {
          if (bonds.broken[a])
            continue;
          const std::size_t k  = bonds.neighbour[a];
          const double      wv = bonds.weighted_volume[a];
          double           *K  = block(k);
          for (unsigned int e = 0; e < dim; ++e)
            {
              const double xi_e = x[k][e] - x[n][e];
              g[e] += wv * xi_e;
              for (unsigned int r = 0; r < dim; ++r)
                K[r * dim + e] -= v[r] * f * wv * xi_e;
            }
        }
      double *K = block(n);
      for (unsigned int r = 0; r < dim; ++r)
        for (unsigned int e = 0; e < dim; ++e)
          K[r * dim + e] += v[r] * f * g[e];
    };

    block(i);
    double g_i[dim] = {};
    for (auto a = bonds.offsets[i]; a < bonds.offsets[i + 1]; ++a)
      {
        if (bonds.broken[a])
          continue;
        const std::size_t j  = bonds.neighbour[a];
        const double      wv = bonds.weighted_volume[a];
        double            xi[dim], xi_xi = 0;
        for (unsigned int e = 0; e < dim; ++e)
          {
            xi[e] = x[j][e] - x[i][e];
            xi_xi += xi[e] * xi[e];
            g_i[e] += wv * xi[e];
          }
        const double s  = Vi * wv * b * (1. / m[i] + 1. / m[j]) / xi_xi;
        double      *Kj = block(j);
        double      *Ki = block(i);
        for (unsigned int r = 0; r < dim; ++r)
          for (unsigned int e = 0; e < dim; ++e)
            {
              Kj[r * dim + e] -= s * xi[r] * xi[e];
              Ki[r * dim + e] += s * xi[r] * xi[e];
            }
        if (!with_dilatation)
          continue;
        double v[dim];
        for (unsigned int e = 0; e < dim; ++e)
          v[e] = Vi * c * wv * xi[e] / m[j];
        subtract_dilatation(j, v);
      }
    if (with_dilatation)
      {
        double v[dim];
        for (unsigned int e = 0; e < dim; ++e)
          v[e] = Vi * c * g_i[e] / m[i];
        subtract_dilatation(i, v);
      }
  }

  template <int dim>
  SymmetricTensor<2, dim>
  OsbForceState<dim>::collapsed_stress(const std::size_t          i,
                                       const std::vector<double> &u,
                                       const std::vector<double> &theta) const
  {
    const auto             &bonds = solid.families();
    const auto             &x     = solid.position;
    SymmetricTensor<2, dim> sigma;
    for (auto k = bonds.offsets[i]; k < bonds.offsets[i + 1]; ++k)
      {
        if (bonds.broken[k])
          continue;
        const std::size_t j = bonds.neighbour[k];
        Tensor<1, dim>    xi;
        double            xi_eta = 0;
        for (unsigned int e = 0; e < dim; ++e)
          {
            xi[e] = x[j][e] - x[i][e];
            xi_eta += xi[e] * (u[dim * j + e] - u[dim * i + e]);
          }
        // t_ij |xi| = (w/m_i) [c theta |xi|^2 + b xi.eta]; times xi (x) xi
        // /|xi|^2 and V_j.
        const double s = bonds.weighted_volume[k] / m[i] *
                         (c * theta[i] + b * xi_eta / xi.norm_square());
        sigma += s * symmetrize(outer_product(xi, xi));
      }
    return sigma;
  }

  template class OsbForceState<2>;
  template class OsbForceState<3>;
} // namespace hfpd
