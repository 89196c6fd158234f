// hfpd: values of a Q1 field at fixed points, on any number of ranks.
#ifndef hfpd_point_evaluator_h
#define hfpd_point_evaluator_h

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace hfpd
{
  using namespace dealii;

  /// Locates each point once (see locate_in_owned_cell); evaluate() returns
  /// the field at every point on every rank.
  template <int dim>
  class PointEvaluator
  {
  public:
    PointEvaluator(const DoFHandler<dim>         &dofs,
                   const std::vector<Point<dim>> &points);

    std::vector<double>
    evaluate(const TrilinosWrappers::MPI::Vector &ghosted_field) const;

    const std::vector<Point<dim>> &
    points() const
    {
      return locations;
    }

    /// A point that this rank evaluates: its cell's DoFs and the shape
    /// function values there (also what a point source needs).
    struct Located
    {
      unsigned int                         point;
      std::vector<types::global_dof_index> dof_indices;
      std::vector<double>                  shape_values;
    };

    const std::vector<Located> &
    points_on_this_rank() const
    {
      return located;
    }

  private:
    MPI_Comm                comm;
    std::vector<Point<dim>> locations;
    std::vector<Located>    located;
  };
} // namespace hfpd

#endif
