#include <hfpd/scene_kinds/scene_kind.h>

namespace hfpd
{
  template <int dim>
  typename SceneKind<dim>::Registry &
  SceneKind<dim>::registry()
  {
    static Registry kinds;
    return kinds;
  }

  template class SceneKind<2>;
  template class SceneKind<3>;
} // namespace hfpd
