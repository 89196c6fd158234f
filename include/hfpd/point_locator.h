// hfpd: which rank evaluates a field at a point, and where in its cell.
#ifndef hfpd_point_locator_h
#define hfpd_point_locator_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/grid/grid_tools_cache.h>

#include <optional>
#include <utility>

namespace hfpd
{
  using namespace dealii;

  /// The cell (and reference point) that contains @p p, if this rank owns
  /// it. Of all cells that contain p (several where p lies on a face or
  /// vertex) the one with the smallest CellId is chosen: every rank that
  /// owns one of them sees all of them (as owned or ghost cells), so exactly
  /// one rank answers and a point on a partition boundary is not counted
  /// twice. @p cache (of the DoFHandler's triangulation) finds the cell
  /// from the nearest vertex (an R-tree) instead of a search of the whole
  /// mesh per point; @p hint, the cell of the last point found, speeds up
  /// the search for points near each other.
  template <int dim>
  std::optional<
    std::pair<typename DoFHandler<dim>::active_cell_iterator, Point<dim>>>
  locate_in_owned_cell(const DoFHandler<dim>                             &dofs,
                       const GridTools::Cache<dim>                       &cache,
                       const Point<dim>                                  &p,
                       typename Triangulation<dim>::active_cell_iterator &hint);
} // namespace hfpd

#endif
