// hfpd: a checkpoint, the whole state of a run at the end of a step, from
// which 'hfpd SCENE.prm --resume' continues. Every class that holds state
// across steps writes it here and reads it back in one function,
// serialize(Checkpoint &), whose direction saving() tells, in the manner
// of boost::serialization's `ar & x`.
//
// Nodal values are keyed by the node's position (on a lattice of dx/1024
// from the box's corner), not by a DoF index or a rank: the mesh is the
// same on any number of ranks, its numbering is not, so a checkpoint
// written on one rank count resumes on another. Rank 0 gathers and writes
// one file, atomically (to a temporary file, synced, then renamed over
// the previous checkpoint, which stays complete until then); every rank
// reads it whole.
#ifndef hfpd_output_checkpoint_h
#define hfpd_output_checkpoint_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/lac/trilinos_vector.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

namespace hfpd
{
  using namespace dealii;

  template <int dim>
  class Checkpoint
  {
  public:
    /// A node's key: its position on the lattice of dx/1024 from the
    /// box's lower left corner.
    using Key = std::array<std::int64_t, dim>;

    /// An empty checkpoint to fill (saving() is true). @p nodes: the
    /// scalar Q1 DoFHandler whose DoFs the Trilinos fields are indexed by.
    Checkpoint(const DoFHandler<dim> &nodes,
               const Point<dim>      &lower_left,
               const double           dx,
               const MPI_Comm         comm);

    /// The checkpoint in @p path, read on every rank (saving() is false).
    /// Throws InputError if it is unreadable or not from a run of this
    /// dimension.
    Checkpoint(const DoFHandler<dim> &nodes,
               const Point<dim>      &lower_left,
               const double           dx,
               const MPI_Comm         comm,
               const std::string     &path);

    using Box = std::pair<Point<dim>, Point<dim>>;

    /// The boxes stored under @p name (by boxes()) in the checkpoint
    /// @p path (none if it has none), read before there is a mesh to read
    /// the rest for.
    static std::vector<Box>
    stored_boxes(const std::string &path, const std::string &name);

    bool
    saving() const
    {
      return is_saving;
    }

    /// Write the checkpoint to @p path atomically (rank 0; collective);
    /// unless @p durable, without waiting for the disk (the state saved
    /// before each adaptive step, which only this run reads back).
    void
    write(const std::string &path, const bool durable = true) const;

    /// A number that is the same on every rank (rank 0's is written).
    template <typename T>
    void
    value(const std::string &name, T &v)
    {
      static_assert(std::is_arithmetic_v<T>);
      std::vector<double> stored(1, double(v));
      values(name, stored);
      if (!is_saving)
        v = static_cast<T>(stored.at(0));
    }

    /// Numbers that are the same on every rank.
    void
    values(const std::string &name, std::vector<double> &v);

    /// Boxes (lower and upper corner) that are the same on every rank.
    void
    boxes(const std::string &name, std::vector<Box> &v);

    /// Texts that are the same on every rank.
    void
    texts(const std::string &name, std::vector<std::string> &v);

    /// Records of a trivially copyable type, the same on every rank, as
    /// their bytes (the checkpoint is read on the machine that wrote it).
    template <typename Record>
    void
    records(const std::string &name, std::vector<Record> &v)
    {
      static_assert(std::is_trivially_copyable_v<Record>);
      std::vector<std::string> bytes(1);
      if (is_saving)
        bytes[0].assign(reinterpret_cast<const char *>(v.data()),
                        v.size() * sizeof(Record));
      texts(name, bytes);
      if (!is_saving)
        {
          v.resize(bytes.at(0).size() / sizeof(Record));
          if (!v.empty())
            std::memcpy(v.data(), bytes[0].data(), bytes[0].size());
        }
    }

    /// @p n_components values per node at @p points (one rank's nodes,
    /// each owned by one rank): values[n_components k + c] at points[k].
    /// Loading fills @p values at the given points; at a point the
    /// checkpoint does not have, a vertex added by refinement, they are
    /// interpolated in the checkpoint mesh's cell around it; a point in
    /// none throws InputError.
    void
    node_field(const std::string             &name,
               const std::vector<Point<dim>> &points,
               const unsigned int             n_components,
               std::vector<double>           &values);

    /// A scalar Q1 field (ghosted or not) at its owned DoFs.
    void
    node_field(const std::string &name, TrilinosWrappers::MPI::Vector &v);

    /// Ordered pairs of nodes (a bond from the first to the second).
    /// Saving: @p pairs are this rank's; loading: all of them, sorted, to
    /// look up with contains().
    void
    node_pairs(const std::string                              &name,
               std::vector<std::pair<Point<dim>, Point<dim>>> &pairs);

    /// Whether the pairs loaded under @p name hold (@p a, @p b).
    bool
    contains(const std::string &name,
             const Point<dim>  &a,
             const Point<dim>  &b) const;

    Key
    key(const Point<dim> &p) const;

  private:
    /// Store @p v under @p name in @p stored, or read it from there.
    template <typename T>
    void
    exchange(std::map<std::string, T> &stored,
             const std::string        &name,
             T                        &v) const;

    struct NodeData
    {
      unsigned int              n_components = 0;
      std::vector<std::int64_t> keys; // dim per node, sorted once loaded
      std::vector<double>       values;

      template <class Archive>
      void
      serialize(Archive &ar, const unsigned int)
      {
        ar &n_components &keys &values;
      }
    };

    /// Opens @p path, checks its header and hands the archive to
    /// @p reader; throws InputError if it cannot.
    template <typename Reader>
    static void
    read(const std::string &path, const Reader &reader);

    /// The multilinear interpolation of @p data at @p k in the cell of
    /// the checkpoint's mesh around it, into @p value; false if there is
    /// none.
    bool
    interpolate(const NodeData &data, const Key &k, double *value) const;

    const DoFHandler<dim>                           &dofs;
    const Point<dim>                                 origin;
    const double                                     quantum;
    MPI_Comm                                         comm;
    bool                                             is_saving;
    std::map<types::global_dof_index, Point<dim>>    dof_points;
    std::map<std::string, std::vector<double>>       numbers;
    std::map<std::string, std::vector<std::string>>  words;
    std::map<std::string, NodeData>                  nodes;
    std::map<std::string, std::vector<std::int64_t>> pairs; // 2 dim per pair
    /// The checkpoint mesh's active cells: dim keys of the lower corner and
    /// the side (in keys) each, sorted once loaded.
    std::vector<std::int64_t> cells;
    /// The sides of those cells, each once, ascending.
    std::vector<std::int64_t> cell_sides;
  };
} // namespace hfpd

#endif
