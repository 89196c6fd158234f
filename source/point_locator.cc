#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_tools.h>

#include <hfpd/point_locator.h>

namespace hfpd
{
  template <int dim>
  std::optional<
    std::pair<typename DoFHandler<dim>::active_cell_iterator, Point<dim>>>
  locate_in_owned_cell(const DoFHandler<dim> &dofs, const Point<dim> &p)
  {
    const MappingQ<dim> mapping(1);
    std::vector<
      std::pair<typename DoFHandler<dim>::active_cell_iterator, Point<dim>>>
      candidates;
    try
      {
        candidates = GridTools::find_all_active_cells_around_point(mapping,
                                                                   dofs,
                                                                   p,
                                                                   1e-10);
      }
    catch (...)
      {
        // The point lies in the artificial part of this rank's mesh.
        return {};
      }
    std::optional<
      std::pair<typename DoFHandler<dim>::active_cell_iterator, Point<dim>>>
      best;
    for (const auto &[cell, reference] : candidates)
      {
        if (cell->is_artificial())
          continue;
        if (!best || cell->id() < best->first->id())
          best = std::make_pair(cell, reference);
      }
    if (best && !best->first->is_locally_owned())
      best.reset();
    return best;
  }

  template std::optional<
    std::pair<DoFHandler<2>::active_cell_iterator, Point<2>>>
  locate_in_owned_cell<2>(const DoFHandler<2> &, const Point<2> &);
  template std::optional<
    std::pair<DoFHandler<3>::active_cell_iterator, Point<3>>>
  locate_in_owned_cell<3>(const DoFHandler<3> &, const Point<3> &);
} // namespace hfpd
