// hfpd: DarcyFlow's fluid balance (balance(), add_to_balance(),
// stored_volume()): what a step stored, took in and lost, by DoF category.
// The rest of DarcyFlow is in darcy_flow.cc.
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>

#include <hfpd/flow/darcy_flow.h>
#include <hfpd/flow/q1_element_matrices.h>

#include <algorithm>

namespace hfpd
{
  // The discrete fluid balance of the step. With r = (S + theta dt H) p^{n+1}
  // - (S - (1 - theta) dt H) p^n - F (F the dt-weighted inflows) and the
  // rows of H summing to zero, sum_i r_i = stored change - injected. The
  // constrained rows' sum is the inflow through the pressure sides; the
  // free rows' sum is what the linear solver left over (the balance error).
  // The stabilisation's L_s (p^{n+1} - p^n) is in r too (its rows also sum
  // to zero); its share of the constrained rows is reported apart.
  template <int dim>
  typename DarcyFlow<dim>::StepReport
  DarcyFlow<dim>::balance(
    const double                           time,
    const double                           dt,
    const DamagePermeabilityCoupling<dim> &coupling,
    const TrilinosWrappers::MPI::Vector   *skeleton_change) const
  {
    const double                         theta = prm.time.theta;
    const double                         mu_w  = prm.material.fluid_viscosity;
    const unsigned int                   n     = fe.n_dofs_per_cell();
    const MappingQ<dim>                  mapping(1);
    FEFaceValues<dim>                    face_values(mapping,
                                  fe,
                                  QGauss<dim - 1>(2),
                                  update_values | update_quadrature_points |
                                    update_JxW_values);
    std::vector<types::global_dof_index> dof_indices(n);
    double stored = 0, injected = 0, constrained_residual = 0,
           free_residual = 0, stabilisation_inflow = 0;
    std::vector<double> r(n), p_new(n), p_old(n);
    Vector<double>      f(n);
    const double       *p_new_local = solution.trilinos_vector()[0];
    const double       *p_old_local = old_solution.trilinos_vector()[0];
    const int          *lid         = cell_local_indices.data();
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto  &p = coupling[cell->active_cell_index()];
          const double s = p.storage, h = p.permeability / mu_w;
          const double beta_s = stabilisation_coefficient(cell, p);
          const auto &[mass, stiffness, lumped] = cell_matrices(cell);
          cell->get_dof_indices(dof_indices);
          std::fill(r.begin(), r.end(), 0.);
          f = 0;
          add_boundary_inflow(cell, time, dt, face_values, f);
          for (unsigned int j = 0; j < n; ++j)
            {
              p_new[j] = p_new_local[lid[j]];
              p_old[j] = p_old_local[lid[j]];
            }
          lid += n;
          for (unsigned int i = 0; i < n; ++i)
            {
              double stabilisation_term = 0;
              for (unsigned int j = 0; j < n; ++j)
                {
                  const double storage_term =
                    s * mass(i, j) * (p_new[j] - p_old[j]);
                  stored += storage_term;
                  stabilisation_term +=
                    beta_s * stiffness(i, j) * (p_new[j] - p_old[j]);
                  r[i] += storage_term +
                          dt * h * stiffness(i, j) *
                            (theta * p_new[j] + (1 - theta) * p_old[j]);
                }
              r[i] += stabilisation_term - f(i);
              injected += f(i);
              // Summed over all rows the stabilisation is zero: what it
              // puts on the pressure sides' rows it took from the free
              // ones, a flux through those sides.
              double on_sides = 0;
              add_to_balance(dof_indices[i],
                             stabilisation_term,
                             on_sides,
                             free_residual);
              stabilisation_inflow += on_sides;
              add_to_balance(dof_indices[i],
                             r[i] - stabilisation_term,
                             constrained_residual,
                             free_residual);
            }
        }
    for (const auto &source : source_points->points_on_this_rank())
      {
        const double q = source_volume(source.point, time, dt);
        for (unsigned int i = 0; i < n; ++i)
          {
            const double share = q * source.shape_values[i];
            injected += share;
            add_to_balance(source.dof_indices[i],
                           -share,
                           constrained_residual,
                           free_residual);
          }
      }
    // The skeleton's share, Q^T (u^{n+1} - u^n), per owned row.
    double skeleton = 0;
    if (skeleton_change)
      for (const auto i : owned)
        {
          const double c = (*skeleton_change)[i];
          skeleton += c;
          add_to_balance(i, c, constrained_residual, free_residual);
        }
    StepReport report;
    report.skeleton_change  = Utilities::MPI::sum(skeleton, comm);
    report.stored_change    = Utilities::MPI::sum(stored, comm);
    report.injected         = Utilities::MPI::sum(injected, comm);
    report.boundary_inflow  = Utilities::MPI::sum(constrained_residual, comm);
    report.balance_residual = Utilities::MPI::sum(free_residual, comm);
    report.stabilisation_inflow =
      Utilities::MPI::sum(stabilisation_inflow, comm);
    return report;
  }

  template <int dim>
  void
  DarcyFlow<dim>::add_to_balance(const types::global_dof_index dof,
                                 const double                  value,
                                 double                       &constrained,
                                 double                       &free) const
  {
    if (hanging.is_constrained(dof))
      {
        // The weights sum to one; the parents of a 2:1 mesh do not hang.
        for (const auto &[parent, weight] :
             *hanging.get_constraint_entries(dof))
          add_to_balance(parent, weight * value, constrained, free);
        return;
      }
    (constraints.is_constrained(dof) ? constrained : free) += value;
  }

  template <int dim>
  double
  DarcyFlow<dim>::stored_volume(
    const DamagePermeabilityCoupling<dim> &coupling) const
  {
    const unsigned int                   n = fe.n_dofs_per_cell();
    std::vector<types::global_dof_index> dof_indices(n);
    double                               stored = 0;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const double s = coupling[cell->active_cell_index()].storage;
          const auto  &lumped_mass = cell_matrices(cell).lumped_mass;
          cell->get_dof_indices(dof_indices);
          // The rows of M sum to the lumped mass: int s p = sum_j s m_j p_j.
          for (unsigned int j = 0; j < n; ++j)
            stored += s * lumped_mass[j] * solution[dof_indices[j]];
        }
    return Utilities::MPI::sum(stored, comm);
  }

  // The members of this file only: the class is instantiated in
  // darcy_flow.cc.
#define HFPD_INSTANTIATE(dim)                                                   \
  template typename DarcyFlow<dim>::StepReport DarcyFlow<dim>::balance(         \
    const double,                                                               \
    const double,                                                               \
    const DamagePermeabilityCoupling<dim> &,                                    \
    const TrilinosWrappers::MPI::Vector *) const;                               \
  template void   DarcyFlow<dim>::add_to_balance(const types::global_dof_index, \
                                               const double,                  \
                                               double &,                      \
                                               double &) const;               \
  template double DarcyFlow<dim>::stored_volume(                                \
    const DamagePermeabilityCoupling<dim> &) const;
  HFPD_INSTANTIATE(2)
  HFPD_INSTANTIATE(3)
#undef HFPD_INSTANTIATE
} // namespace hfpd
