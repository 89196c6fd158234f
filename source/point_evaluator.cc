#include <hfpd/errors.h>
#include <hfpd/point_evaluator.h>
#include <hfpd/point_locator.h>

#include <sstream>

namespace hfpd
{
  template <int dim>
  PointEvaluator<dim>::PointEvaluator(const DoFHandler<dim>         &dofs,
                                      const std::vector<Point<dim>> &points)
    : comm(dofs.get_communicator())
    , locations(points)
  {
    const auto      &fe = dofs.get_fe();
    std::vector<int> found(points.size(), 0);
    for (unsigned int k = 0; k < points.size(); ++k)
      if (const auto hit = locate_in_owned_cell(dofs, points[k]))
        {
          Located l;
          l.point = k;
          l.dof_indices.resize(fe.n_dofs_per_cell());
          hit->first->get_dof_indices(l.dof_indices);
          for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
            l.shape_values.push_back(fe.shape_value(i, hit->second));
          located.push_back(l);
          found[k] = 1;
        }
    std::vector<int> total = found;
    MPI_Allreduce(
      MPI_IN_PLACE, total.data(), total.size(), MPI_INT, MPI_SUM, comm);
    for (unsigned int k = 0; k < points.size(); ++k)
      if (total[k] != 1)
        {
          std::ostringstream s;
          s << "point (" << points[k] << ") was located on " << total[k]
            << " ranks instead of one";
          throw NumericalError(s.str());
        }
  }

  template <int dim>
  std::vector<double>
  PointEvaluator<dim>::evaluate(
    const TrilinosWrappers::MPI::Vector &ghosted_field) const
  {
    std::vector<double> values(locations.size(), 0.);
    for (const auto &l : located)
      for (unsigned int i = 0; i < l.dof_indices.size(); ++i)
        values[l.point] += l.shape_values[i] * ghosted_field[l.dof_indices[i]];
    MPI_Allreduce(
      MPI_IN_PLACE, values.data(), values.size(), MPI_DOUBLE, MPI_SUM, comm);
    return values;
  }

  template class PointEvaluator<2>;
  template class PointEvaluator<3>;
} // namespace hfpd
