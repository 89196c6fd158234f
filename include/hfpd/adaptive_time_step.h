// hfpd: the length of the next step under 'Time/Step control = adaptive',
// and whether the step just taken stands.
//
// The error estimate is that of implicit Euler against its linear
// predictor (Milne's device; Gresho, Lee and Sani 1980): with
// p* = p^n + (dt/dt_old)(p^n - p^{n-1}) the extrapolation of the last two
// steps, Taylor expansion gives p^{n+1} - p(t_{n+1}) = dt^2 p''/2 and
// p* - p(t_{n+1}) = -dt (dt + dt_old) p''/2, so the step's local error is
//   e = dt/(2 dt + dt_old) |p^{n+1} - p*|,
// measured in the max norm over the nodes, relative to the largest |p| of
// the run so far. It costs no extra solve. For theta < 1 the scheme's own
// error is smaller, so e bounds it. With f = max(0.1, 0.9 sqrt(tol/e))
// (the exponent of a first-order estimate), a step with e > tol is
// followed by dt f; one within the tolerance by dt 'Maximum step growth'
// where f allows that much, otherwise by the same dt: a step that stays
// the same lets the solvers reuse what depends on it (the monolithic
// step's factorisation, the flow's matrix), which growing by a few per
// cent each step would throw away (on Ex. 1, 23 factorisations in 22
// steps took 60 % of the run).
//
// A step that broke bonds has a jump in p that no step length removes:
// it gets no estimate, and the next one none either (its predictor would
// extrapolate the jump); their length is kept. Rejections (a step whose e
// exceeds twice the tolerance, that broke more than 'Maximum bonds broken
// per step', or whose solve failed) are decided here and carried out by the
// driver, which repeats the step from the state saved before it.
#ifndef hfpd_adaptive_time_step_h
#define hfpd_adaptive_time_step_h

#include <deal.II/base/types.h>
#include <deal.II/lac/trilinos_vector.h>

#include <hfpd/output/checkpoint.h>
#include <hfpd/parameters.h>

#include <string>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class AdaptiveTimeStep
  {
  public:
    explicit AdaptiveTimeStep(const Parameters &prm);

    bool
    is_on() const
    {
      return control.control == StepControl::adaptive;
    }

    /// The length the next step should have (before TimeGrid lands it on a
    /// stop).
    double
    step() const
    {
      return desired;
    }

    /// The smallest step it cuts to.
    double
    min_step() const
    {
      return smallest;
    }

    /// Before a step: the pressure p^n at its start.
    void
    begin_step(const TrilinosWrappers::MPI::Vector &p);

    struct Verdict
    {
      bool accepted = true;
      /// Why a step was rejected, for the screen.
      std::string reason;
      /// The step to repeat it with.
      double retry = 0;
    };

    /// After a step of @p dt that reached @p p (@p shortened: TimeGrid
    /// made it shorter than step() to land on a stop) and broke
    /// @p bonds_broken bonds. If it is accepted, the next step() follows
    /// from it.
    Verdict
    assess(const double                         dt,
           const bool                           shortened,
           const TrilinosWrappers::MPI::Vector &p,
           const types::global_dof_index        bonds_broken);

    /// After a step of @p dt whose solve failed with @p what: rejected
    /// unless dt is already the smallest.
    Verdict
    assess_failure(const double dt, const std::string &what) const;

    /// After the driver has gone back to the state before a rejected step:
    /// repeat it with @p dt.
    void
    repeat_with(const double dt)
    {
      desired = dt;
      ++n_rejected;
    }

    /// The estimate of the last accepted step (-1: none).
    double
    last_error() const
    {
      return error;
    }

    /// The steps rejected so far.
    unsigned int
    rejections() const
    {
      return n_rejected;
    }

    /// Write or read the step, the history and the counts; @p p: the
    /// flow's pressure, whose owned entries the history has.
    void
    serialize(Checkpoint<dim>                     &checkpoint,
              const TrilinosWrappers::MPI::Vector &p);

  private:
    const StepControlParameters   control;
    const double                  smallest, largest;
    double                        desired;
    double                        previous_dt = 0;
    bool                          has_history = false;
    double                        p_scale     = 0;
    double                        error       = -1;
    unsigned int                  n_rejected  = 0;
    TrilinosWrappers::MPI::Vector p_start;    // p^n, owned entries
    TrilinosWrappers::MPI::Vector p_previous; // p^{n-1}, owned entries
  };
} // namespace hfpd

#endif
