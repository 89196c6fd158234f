#include <deal.II/base/bounding_box.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/numerics/rtree.h>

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
    const auto           &fe = dofs.get_fe();
    const MappingQ<dim>   mapping(1);
    GridTools::Cache<dim> cache(dofs.get_triangulation(), mapping);
    typename Triangulation<dim>::active_cell_iterator hint;
    // Only the points in an owned cell's box are searched for: the search
    // for a point in another rank's part of the mesh goes through every
    // cell before it gives up (it made the set-up of a 2-rank run of
    // Ex. 5 case 1 take 3.2 s against 0.24 s on 1 rank).
    std::vector<BoundingBox<dim>> boxes;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          boxes.push_back(cell->bounding_box());
          boxes.back().extend(1e-8 * cell->diameter());
        }
    const auto       owned_cells = pack_rtree(boxes);
    std::vector<int> found(points.size(), 0);
    for (unsigned int k = 0; k < points.size(); ++k)
      {
        const bool near_owned_cell =
          owned_cells.qbegin(boost::geometry::index::intersects(points[k])) !=
          owned_cells.qend();
        if (!near_owned_cell)
          continue;
        if (const auto hit = locate_in_owned_cell(dofs, cache, points[k], hint))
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
