// hfpd: the peridynamic solid. This part holds the PD nodes (deal.II
// particles at the Q1 vertices), their bond families across MPI ranks and
// the nodal damage of Eq. 1.13.4. Forces and quasi-static solvers build on
// these families.
#ifndef hfpd_peridynamic_solid_h
#define hfpd_peridynamic_solid_h

#include <deal.II/base/mpi.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/particles/particle_handler.h>

#include <hfpd/output/checkpoint.h>
#include <hfpd/peridynamics/bond_families.h>
#include <hfpd/peridynamics/halo_exchange.h>
#include <hfpd/peridynamics/node_halo.h>
#include <hfpd/scene.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class PeridynamicSolid
  {
  public:
    /// @p node_dofs is a scalar Q1 DoFHandler: one PD node per vertex, whose
    /// DoF index is the node's global index (particle id).
    PeridynamicSolid(const Scene<dim>      &scene,
                     const DoFHandler<dim> &node_dofs,
                     const MPI_Comm         comm);

    /// Create the particles, node volumes, halo and families; break the
    /// bonds that cross initial or natural cracks. @p with_mechanics: also
    /// the outer halo (2 delta) and the families of the halo nodes within
    /// delta, which the forces and the tangent need.
    void
    setup(const bool with_mechanics = false);

    /// Break the intact bonds whose stretch under the displacement @p u
    /// (dim values per local node) exceeds @p s_c; returns the number of
    /// newly broken bonds over all ranks.
    types::global_dof_index
    break_bonds(const std::vector<double> &u, const double s_c);

    /// |xi| of bond k of local node i in the reference state.
    double
    bond_length(const std::size_t i, const std::size_t k) const
    {
      return position[i].distance(position[bonds.neighbour[k]]);
    }

    /// A bond's stretch and its two ends.
    struct BondStretch
    {
      double     stretch;
      Point<dim> from, to;
    };

    /// The intact bond of the owned nodes with the largest stretch under
    /// @p u; the same on every rank. Before any bond breaks and under a
    /// load proportional to a parameter, s_c over its stretch is the factor
    /// on that load at which the first bond breaks.
    BondStretch
    largest_intact_stretch(const std::vector<double> &u) const;

    /// The largest stretch of local node @p i's intact bonds under @p u,
    /// finite element ends included (-1 without intact bonds).
    double
    largest_intact_stretch_of(const std::size_t          i,
                              const std::vector<double> &u) const;

    /// Copy the owned nodes' displacement into the particle properties.
    void
    copy_displacement_to_particles(const std::vector<double> &u);

    /// Owned nodes, then the halo nodes that have families ([0, n_family)),
    /// then the outer halo.
    std::size_t
    n_family_nodes() const
    {
      return n_family;
    }

    std::size_t
    n_local_nodes() const
    {
      return position.size();
    }

    /// Fill the halo part of a node field from the owners.
    const HaloExchange &
    halo_exchange() const
    {
      return exchange;
    }

    const DoFHandler<dim> &
    node_dof_handler() const
    {
      return node_dofs;
    }

    MPI_Comm
    communicator() const
    {
      return comm;
    }

    const Scene<dim> &
    scene_of() const
    {
      return scene;
    }

    /// Write or read the broken bonds (by their ends' positions); loading
    /// also updates the damage. Collective.
    void
    serialize(Checkpoint<dim> &checkpoint);

    /// Write or read the owned nodes' part of @p values (@p n_components
    /// per local node) under @p name; the halo's part is left as it is.
    void
    serialize_owned(Checkpoint<dim>     &checkpoint,
                    const std::string   &name,
                    const unsigned int   n_components,
                    std::vector<double> &values) const;

    /// Nodal damage phi_i = 1 - sum_j w V_j mu_ij / sum_j w V_j (Eq. 1.13.4)
    /// with the Gaussian influence function w = exp(-|xi|^2/delta^2).
    void
    update_damage();

    /// Copy the owned nodes' damage into a Q1 vector (owned entries only;
    /// the caller compresses and ghosts it).
    void
    copy_damage_to(TrilinosWrappers::MPI::Vector &node_field) const;

    std::size_t
    n_owned_nodes() const
    {
      return position.size() - halo.position.size();
    }

    types::global_dof_index
    n_global_bonds() const;

    /// PD nodes over all ranks (the rest are finite element vertices).
    types::global_dof_index
    n_global_peridynamic_nodes() const
    {
      return Utilities::MPI::sum<types::global_dof_index>(
        std::count(peridynamic.begin(),
                   peridynamic.begin() + n_owned_nodes(),
                   std::uint8_t(1)),
        comm);
    }

    const BondFamilies &
    families() const
    {
      return bonds;
    }

    const Particles::ParticleHandler<dim> &
    particles() const
    {
      return particle_handler;
    }

    /// Position, global index and volume of local node i (owned nodes
    /// first, then the halo).
    std::vector<Point<dim>>              position;
    std::vector<types::global_dof_index> global_index;
    std::vector<double>                  volume;
    /// Damage of the local nodes (the halo's from their owners).
    std::vector<double> damage;
    /// Whether local node i is a PD node (1) or a finite element vertex (0)
    /// of a hybrid solid ('Peridynamics/PD zone').
    std::vector<std::uint8_t> peridynamic;

    /// Whether some local node is a finite element vertex.
    bool
    has_finite_element_nodes() const
    {
      return scene.is_hybrid();
    }

    /// Only bonds between two PD nodes break (a finite element vertex's
    /// stiffness does not come from its bonds).
    bool
    breakable(const std::size_t i, const std::size_t k) const
    {
      return peridynamic[i] && peridynamic[bonds.neighbour[k]];
    }

  private:
    /// (|xi + eta| - |xi|)/|xi| of bond k of node i under @p u.
    double
    bond_stretch(const std::size_t          i,
                 const std::size_t          k,
                 const std::vector<double> &u) const;

    void
    create_particles();
    void
    compute_volumes();
    void
    build_families(const bool with_halo_families);

    const Scene<dim>               &scene;
    const DoFHandler<dim>          &node_dofs;
    MPI_Comm                        comm;
    MappingQ<dim>                   mapping;
    Particles::ParticleHandler<dim> particle_handler;
    NodeHalo<dim>                   halo;
    BondFamilies                    bonds;
    std::size_t                     n_family = 0;
    HaloExchange                    exchange;
  };
} // namespace hfpd

#endif
