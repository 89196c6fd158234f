#include <hfpd/peridynamics/solid_boundary_conditions.h>

namespace hfpd
{
  template <int dim>
  SolidBoundaryConditions<dim>::SolidBoundaryConditions(
    const PeridynamicSolid<dim> &solid)
    : solid(solid)
    , scene(solid.scene_of())
  {
    const std::size_t n = solid.n_local_nodes();
    constrained.assign(dim * n, false);
    value.assign(dim * n, 0.);
    traction_force.assign(dim * solid.n_owned_nodes(), 0.);
    const double layer = scene.solid_layer_thickness + 1e-8 * scene.dx;
    for (unsigned int s = 0; s < 2 * dim; ++s)
      {
        const SolidBoundaryType type = scene.solid_sides[s].type;
        has_traction = has_traction || type == SolidBoundaryType::traction;
        if (type != SolidBoundaryType::fixed &&
            type != SolidBoundaryType::roller &&
            type != SolidBoundaryType::displacement)
          continue;
        for (std::size_t i = 0; i < n; ++i)
          if (on_side(i, s, layer))
            for (unsigned int d = 0; d < dim; ++d)
              if (type != SolidBoundaryType::roller || d == s / 2)
                constrained[dim * i + d] = true;
      }
  }

  template <int dim>
  bool
  SolidBoundaryConditions<dim>::on_side(const std::size_t  i,
                                        const unsigned int s,
                                        const double       distance) const
  {
    const unsigned int axis = s / 2;
    const double       x    = solid.position[i][axis];
    return (s % 2 == 0) ? x <= scene.lower_left[axis] + distance :
                          x >= scene.upper_right[axis] - distance;
  }

  template <int dim>
  void
  SolidBoundaryConditions<dim>::update(const double t)
  {
    const std::size_t n     = solid.n_local_nodes();
    const double      layer = scene.solid_layer_thickness + 1e-8 * scene.dx;
    std::fill(value.begin(), value.end(), 0.);
    std::fill(traction_force.begin(), traction_force.end(), 0.);
    for (unsigned int s = 0; s < 2 * dim; ++s)
      {
        const auto &side = scene.solid_sides[s];
        if (side.type == SolidBoundaryType::fixed ||
            side.type == SolidBoundaryType::roller)
          for (std::size_t i = 0; i < n; ++i)
            if (on_side(i, s, layer))
              for (unsigned int d = 0; d < dim; ++d)
                if (side.type == SolidBoundaryType::fixed || d == s / 2)
                  value[dim * i + d] = 0;
        if (side.type == SolidBoundaryType::displacement)
          {
            side.value->set_time(t);
            for (std::size_t i = 0; i < n; ++i)
              if (on_side(i, s, layer))
                for (unsigned int d = 0; d < dim; ++d)
                  value[dim * i + d] = side.value->value(solid.position[i], d);
          }
        if (side.type == SolidBoundaryType::traction)
          {
            side.value->set_time(t);
            const double tiny = 1e-8 * scene.dx;
            for (std::size_t i = 0; i < solid.n_owned_nodes(); ++i)
              if (on_side(i, s, tiny))
                {
                  // The node's share of the side: dx per tangential
                  // direction, half of it at the side's ends.
                  double area = 1;
                  for (unsigned int a = 0; a < dim; ++a)
                    if (a != s / 2)
                      {
                        const double x   = solid.position[i][a];
                        const bool   end = x <= scene.lower_left[a] + tiny ||
                                         x >= scene.upper_right[a] - tiny;
                        area *= end ? scene.dx / 2 : scene.dx;
                      }
                  for (unsigned int d = 0; d < dim; ++d)
                    traction_force[dim * i + d] +=
                      area * side.value->value(solid.position[i], d);
                }
          }
      }
  }

  template class SolidBoundaryConditions<2>;
  template class SolidBoundaryConditions<3>;
} // namespace hfpd
