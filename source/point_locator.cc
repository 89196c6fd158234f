#include <deal.II/grid/grid_tools.h>

#include <hfpd/point_locator.h>

namespace hfpd
{
  template <int dim>
  std::optional<
    std::pair<typename DoFHandler<dim>::active_cell_iterator, Point<dim>>>
  locate_in_owned_cell(const DoFHandler<dim>                             &dofs,
                       const GridTools::Cache<dim>                       &cache,
                       const Point<dim>                                  &p,
                       typename Triangulation<dim>::active_cell_iterator &hint)
  {
    const auto &tria = cache.get_triangulation();
    std::vector<
      std::pair<typename Triangulation<dim>::active_cell_iterator, Point<dim>>>
      candidates;
    try
      {
        const auto first =
          GridTools::find_active_cell_around_point(cache, p, hint, {}, 1e-10);
        if (first.first == tria.end() ||
            first.first.state() != IteratorState::valid)
          return {};
        hint       = first.first;
        candidates = GridTools::find_all_active_cells_around_point(
          cache.get_mapping(), tria, p, 1e-10, first);
      }
    catch (...)
      {
        // The point lies in the artificial part of this rank's mesh.
        return {};
      }
    std::optional<
      std::pair<typename Triangulation<dim>::active_cell_iterator, Point<dim>>>
      best;
    for (const auto &[cell, reference] : candidates)
      {
        if (cell->is_artificial())
          continue;
        if (!best || cell->id() < best->first->id())
          best = std::make_pair(cell, reference);
      }
    if (!best || !best->first->is_locally_owned())
      return {};
    return std::make_pair(
      typename DoFHandler<dim>::active_cell_iterator(
        &tria, best->first->level(), best->first->index(), &dofs),
      best->second);
  }

  template std::optional<
    std::pair<DoFHandler<2>::active_cell_iterator, Point<2>>>
  locate_in_owned_cell<2>(const DoFHandler<2> &,
                          const GridTools::Cache<2> &,
                          const Point<2> &,
                          Triangulation<2>::active_cell_iterator &);
  template std::optional<
    std::pair<DoFHandler<3>::active_cell_iterator, Point<3>>>
  locate_in_owned_cell<3>(const DoFHandler<3> &,
                          const GridTools::Cache<3> &,
                          const Point<3> &,
                          Triangulation<3>::active_cell_iterator &);
} // namespace hfpd
