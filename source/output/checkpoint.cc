#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/mapping_q1.h>

#include <hfpd/errors.h>
#include <hfpd/output/checkpoint.h>

#include <algorithm>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/map.hpp>
#include <boost/serialization/string.hpp>
#include <boost/serialization/vector.hpp>
#include <cerrno>
#include <cmath>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numeric>
#include <sstream>
#include <unistd.h>

namespace hfpd
{
  namespace
  {
    // Changes whenever what a checkpoint holds changes: an older one is
    // refused rather than misread.
    const std::string  magic   = "hfpd checkpoint";
    constexpr unsigned version = 3;

    // Sorts blocks of @p width keys of @p keys (with their @p values of
    // @p n_values each) and returns them.
    void
    sort_blocks(std::vector<std::int64_t> &keys,
                const unsigned int         width,
                std::vector<double>       *values,
                const unsigned int         n_values)
    {
      std::vector<std::size_t> order(keys.size() / width);
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return std::lexicographical_compare(keys.begin() + a * width,
                                            keys.begin() + (a + 1) * width,
                                            keys.begin() + b * width,
                                            keys.begin() + (b + 1) * width);
      });
      std::vector<std::int64_t> sorted_keys;
      std::vector<double>       sorted_values;
      sorted_keys.reserve(keys.size());
      for (const auto k : order)
        {
          sorted_keys.insert(sorted_keys.end(),
                             keys.begin() + k * width,
                             keys.begin() + (k + 1) * width);
          if (values)
            sorted_values.insert(sorted_values.end(),
                                 values->begin() + k * n_values,
                                 values->begin() + (k + 1) * n_values);
        }
      keys.swap(sorted_keys);
      if (values)
        values->swap(sorted_values);
    }

    // The index of the block @p wanted (of keys.size()/width sorted
    // blocks), or -1.
    long
    find_block(const std::vector<std::int64_t> &keys,
               const unsigned int               width,
               const std::int64_t              *wanted)
    {
      long low = 0, high = long(keys.size() / width);
      while (low < high)
        {
          const long mid = (low + high) / 2;
          const auto cmp =
            std::lexicographical_compare(keys.begin() + mid * width,
                                         keys.begin() + (mid + 1) * width,
                                         wanted,
                                         wanted + width);
          if (cmp)
            low = mid + 1;
          else
            high = mid;
        }
      if (low < long(keys.size() / width) &&
          std::equal(wanted, wanted + width, keys.begin() + low * width))
        return low;
      return -1;
    }

    // Every rank's @p local, concatenated in rank order on rank 0 (empty
    // elsewhere), as raw bytes: deal.II's Utilities::MPI::gather packs each
    // part with zlib, which made the state saved before an adaptive step of
    // Ex. 2 (10,000 nodes) cost 90 ms, 15 times the step itself.
    template <typename T>
    std::vector<T>
    gather_on_root(const MPI_Comm comm, const std::vector<T> &local)
    {
      static_assert(std::is_trivially_copyable_v<T>);
      const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
      if (n_ranks == 1)
        return local;
      const bool        root  = Utilities::MPI::this_mpi_process(comm) == 0;
      const std::size_t bytes = local.size() * sizeof(T);
      if (bytes > std::size_t(std::numeric_limits<int>::max()))
        throw NumericalError("a checkpoint field of " + std::to_string(bytes) +
                             " bytes on one rank is beyond MPI's int counts.");
      int              count = int(bytes);
      std::vector<int> counts(root ? n_ranks : 0), offsets(counts.size());
      MPI_Gather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
      std::vector<T> all;
      if (root)
        {
          std::size_t total = 0;
          for (unsigned int r = 0; r < n_ranks; ++r)
            {
              if (total > std::size_t(std::numeric_limits<int>::max()))
                throw NumericalError(
                  "a checkpoint field beyond MPI's int counts.");
              offsets[r] = int(total);
              total += counts[r];
            }
          all.resize(total / sizeof(T));
        }
      MPI_Gatherv(local.data(),
                  count,
                  MPI_BYTE,
                  all.data(),
                  counts.data(),
                  offsets.data(),
                  MPI_BYTE,
                  0,
                  comm);
      return all;
    }

    void
    write_all(const int fd, const std::string &bytes, const std::string &path)
    {
      std::size_t done = 0;
      while (done < bytes.size())
        {
          const ssize_t n =
            ::write(fd, bytes.data() + done, bytes.size() - done);
          if (n < 0 && errno == EINTR)
            continue;
          if (n <= 0)
            throw NumericalError("cannot write the checkpoint '" + path +
                                 "': " + std::strerror(errno) +
                                 "; the previous checkpoint is kept.");
          done += n;
        }
    }
  } // namespace

  template <int dim>
  Checkpoint<dim>::Checkpoint(const DoFHandler<dim> &node_dofs,
                              const Point<dim>      &lower_left,
                              const double           dx,
                              const MPI_Comm         comm)
    : dofs(node_dofs)
    , origin(lower_left)
    , quantum(dx / 1024)
    , comm(comm)
    , is_saving(true)
  {}

  template <int dim>
  Checkpoint<dim>::Checkpoint(const DoFHandler<dim> &node_dofs,
                              const Point<dim>      &lower_left,
                              const double           dx,
                              const MPI_Comm         comm,
                              const std::string     &path)
    : Checkpoint(node_dofs, lower_left, dx, comm)
  {
    is_saving = false;
    read(path, [&](boost::archive::binary_iarchive &in) {
      in >> numbers >> words >> nodes >> pairs >> cells;
    });
    // Sorted here, for the look-ups, rather than each time one is saved:
    // the state saved before every adaptive step is read back only when a
    // step is rejected.
    for (auto &[name, data] : nodes)
      sort_blocks(data.keys, dim, &data.values, data.n_components);
    for (auto &[name, keys] : pairs)
      sort_blocks(keys, 2 * dim, nullptr, 0);
    sort_blocks(cells, dim + 1, nullptr, 0);
    for (std::size_t c = dim; c < cells.size(); c += dim + 1)
      cell_sides.push_back(cells[c]);
    std::sort(cell_sides.begin(), cell_sides.end());
    cell_sides.erase(std::unique(cell_sides.begin(), cell_sides.end()),
                     cell_sides.end());
  }

  template <int dim>
  template <typename Reader>
  void
  Checkpoint<dim>::read(const std::string &path, const Reader &reader)
  {
    std::ifstream file(path, std::ios::binary);
    if (!file)
      throw InputError("cannot read the checkpoint '" + path + "'.");
    try
      {
        boost::archive::binary_iarchive in(file);
        std::string                     m;
        unsigned int                    v = 0, d = 0;
        in >> m >> v >> d;
        if (m != magic || v != version || d != dim)
          throw InputError("'" + path + "' is not a checkpoint of a " +
                           std::to_string(dim) + "D run of this hfpd (format " +
                           std::to_string(version) + ").");
        reader(in);
      }
    catch (const boost::archive::archive_exception &e)
      {
        throw InputError("the checkpoint '" + path +
                         "' cannot be read: " + e.what() + ".");
      }
  }

  namespace
  {
    template <int dim>
    std::vector<std::pair<Point<dim>, Point<dim>>>
    unflatten_boxes(const std::vector<double> &corners)
    {
      std::vector<std::pair<Point<dim>, Point<dim>>> boxes(corners.size() /
                                                           (2 * dim));
      for (std::size_t b = 0; b < boxes.size(); ++b)
        for (unsigned int d = 0; d < dim; ++d)
          {
            boxes[b].first[d]  = corners[2 * dim * b + d];
            boxes[b].second[d] = corners[2 * dim * b + dim + d];
          }
      return boxes;
    }
  } // namespace

  template <int dim>
  std::vector<typename Checkpoint<dim>::Box>
  Checkpoint<dim>::stored_boxes(const std::string &path,
                                const std::string &name)
  {
    std::map<std::string, std::vector<double>> stored;
    read(path, [&](boost::archive::binary_iarchive &in) { in >> stored; });
    const auto it = stored.find(name);
    return it == stored.end() ? std::vector<Box>() :
                                unflatten_boxes<dim>(it->second);
  }

  template <int dim>
  void
  Checkpoint<dim>::boxes(const std::string &name, std::vector<Box> &v)
  {
    std::vector<double> corners;
    for (const auto &[low, high] : v)
      for (const auto &p : {low, high})
        for (unsigned int d = 0; d < dim; ++d)
          corners.push_back(p[d]);
    values(name, corners);
    if (!is_saving)
      v = unflatten_boxes<dim>(corners);
  }

  template <int dim>
  typename Checkpoint<dim>::Key
  Checkpoint<dim>::key(const Point<dim> &p) const
  {
    Key k;
    for (unsigned int d = 0; d < dim; ++d)
      k[d] = std::llround((p[d] - origin[d]) / quantum);
    return k;
  }

  template <int dim>
  template <typename T>
  void
  Checkpoint<dim>::exchange(std::map<std::string, T> &stored,
                            const std::string        &name,
                            T                        &v) const
  {
    if (is_saving)
      stored[name] = v;
    else if (const auto it = stored.find(name); it != stored.end())
      v = it->second;
    else
      throw InputError("the checkpoint has no '" + name + "'.");
  }

  template <int dim>
  void
  Checkpoint<dim>::values(const std::string &name, std::vector<double> &v)
  {
    exchange(numbers, name, v);
  }

  template <int dim>
  void
  Checkpoint<dim>::texts(const std::string &name, std::vector<std::string> &v)
  {
    exchange(words, name, v);
  }

  template <int dim>
  void
  Checkpoint<dim>::node_field(const std::string             &name,
                              const std::vector<Point<dim>> &points,
                              const unsigned int             n_components,
                              std::vector<double>           &v)
  {
    if (is_saving)
      {
        std::vector<std::int64_t> keys;
        for (const auto &p : points)
          for (const auto k : key(p))
            keys.push_back(k);
        NodeData data;
        data.n_components = n_components;
        data.keys         = gather_on_root(comm, keys);
        data.values       = gather_on_root(comm, v);
        nodes[name]       = std::move(data);
        return;
      }
    const auto it = nodes.find(name);
    if (it == nodes.end() || it->second.n_components != n_components)
      throw InputError("the checkpoint has no field '" + name + "' of " +
                       std::to_string(n_components) + " components.");
    const auto &data = it->second;
    v.resize(n_components * points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
      {
        const Key  k     = key(points[i]);
        const long block = find_block(data.keys, dim, k.data());
        if (block >= 0)
          for (unsigned int c = 0; c < n_components; ++c)
            v[n_components * i + c] = data.values[n_components * block + c];
        else if (!interpolate(data, k, &v[n_components * i]))
          {
            std::ostringstream s;
            s << "the checkpoint has no node at (" << points[i] << ") for '"
              << name << "', nor a cell of its mesh around it: it was "
              << "written for another mesh.";
            throw InputError(s.str());
          }
      }
  }

  // A vertex the mesh gained by refinement lies in a cell of the
  // checkpoint's mesh, whose corners it has: the Q1 field there is
  // multilinear in the corners' values (a hanging corner's value satisfies
  // its constraint already). Cells are aligned on multiples of their side
  // from the box's corner, so the cell of side h around k starts at
  // floor(k/h) h; the one side at which such a cell is active is the cell.
  template <int dim>
  bool
  Checkpoint<dim>::interpolate(const NodeData &data,
                               const Key      &k,
                               double         *value) const
  {
    for (const std::int64_t h : cell_sides)
      for (unsigned int shift = 0; shift < (1u << dim); ++shift)
        {
          // On a cell's lower side the vertex is on the upper side of the
          // cell below too (the only one at the box's upper side).
          std::array<std::int64_t, dim + 1> cell;
          bool                              valid = true;
          for (unsigned int d = 0; d < dim; ++d)
            {
              cell[d] = (k[d] / h) * h; // keys are >= 0
              if (shift & (1u << d))
                {
                  valid = valid && cell[d] == k[d];
                  cell[d] -= h;
                }
            }
          cell[dim] = h;
          if (!valid || find_block(cells, dim + 1, cell.data()) < 0)
            continue;
          for (unsigned int c = 0; c < data.n_components; ++c)
            value[c] = 0;
          for (unsigned int corner = 0; corner < (1u << dim); ++corner)
            {
              Key    at;
              double weight = 1;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  const bool   upper = corner & (1u << d);
                  const double t     = double(k[d] - cell[d]) / double(h);
                  at[d]              = cell[d] + (upper ? h : 0);
                  weight *= upper ? t : 1 - t;
                }
              const long block = find_block(data.keys, dim, at.data());
              if (block < 0)
                return false;
              for (unsigned int c = 0; c < data.n_components; ++c)
                value[c] += weight * data.values[data.n_components * block + c];
            }
          return true;
        }
    return false;
  }

  template <int dim>
  void
  Checkpoint<dim>::node_field(const std::string             &name,
                              TrilinosWrappers::MPI::Vector &v)
  {
    if (dof_points.empty())
      DoFTools::map_dofs_to_support_points(MappingQ1<dim>(), dofs, dof_points);
    const IndexSet                       owned = v.locally_owned_elements();
    std::vector<Point<dim>>              points;
    std::vector<types::global_dof_index> indices;
    for (const auto i : owned)
      {
        indices.push_back(i);
        points.push_back(dof_points.at(i));
      }
    std::vector<double> values;
    if (is_saving)
      for (const auto i : indices)
        values.push_back(v[i]);
    node_field(name, points, 1, values);
    if (is_saving)
      return;
    TrilinosWrappers::MPI::Vector filled(owned, comm);
    for (std::size_t k = 0; k < indices.size(); ++k)
      filled[indices[k]] = values[k];
    filled.compress(VectorOperation::insert);
    v = filled;
  }

  template <int dim>
  void
  Checkpoint<dim>::node_pairs(
    const std::string                              &name,
    std::vector<std::pair<Point<dim>, Point<dim>>> &given)
  {
    if (!is_saving)
      {
        if (pairs.find(name) == pairs.end())
          throw InputError("the checkpoint has no '" + name + "'.");
        return;
      }
    std::vector<std::int64_t> keys;
    for (const auto &[a, b] : given)
      for (const auto &p : {a, b})
        for (const auto k : key(p))
          keys.push_back(k);
    pairs[name] = gather_on_root(comm, keys);
  }

  template <int dim>
  bool
  Checkpoint<dim>::contains(const std::string &name,
                            const Point<dim>  &a,
                            const Point<dim>  &b) const
  {
    std::array<std::int64_t, 2 * dim> wanted;
    const Key                         ka = key(a), kb = key(b);
    std::copy(ka.begin(), ka.end(), wanted.begin());
    std::copy(kb.begin(), kb.end(), wanted.begin() + dim);
    return find_block(pairs.at(name), 2 * dim, wanted.data()) >= 0;
  }

  template <int dim>
  void
  Checkpoint<dim>::write(const std::string &path, const bool durable) const
  {
    // The mesh's active cells, each its lower corner's key and its side,
    // for a run on a refined mesh to interpolate at its new vertices.
    std::vector<std::int64_t> owned_cells;
    for (const auto &cell : dofs.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          const auto box = cell->bounding_box();
          for (const auto k : key(box.get_boundary_points().first))
            owned_cells.push_back(k);
          owned_cells.push_back(std::llround(box.side_length(0) / quantum));
        }
    const std::vector<std::int64_t> all_cells =
      gather_on_root(comm, owned_cells);
    std::string failure;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      try
        {
          std::ostringstream bytes(std::ios::binary);
          {
            boost::archive::binary_oarchive out(bytes);
            const unsigned int              v = version, d = dim;
            out << magic << v << d << numbers << words << nodes << pairs
                << all_cells;
          }
          // A kill at any moment leaves either the old checkpoint or the
          // new one, each complete: the rename is atomic, and the data are
          // on disk before it.
          const std::string temporary = path + ".partial";
          const int         fd =
            ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
          if (fd < 0)
            throw NumericalError("cannot write the checkpoint '" + temporary +
                                 "': " + std::strerror(errno) + ".");
          write_all(fd, bytes.str(), temporary);
          const bool synced = !durable || ::fsync(fd) == 0;
          ::close(fd);
          if (!synced || std::rename(temporary.c_str(), path.c_str()) != 0)
            throw NumericalError("cannot complete the checkpoint '" + path +
                                 "': " + std::strerror(errno) +
                                 "; the previous checkpoint is kept.");
          const auto folder = std::filesystem::path(path).parent_path();
          const int  dir    = durable ?
                                ::open(folder.empty() ? "." : folder.c_str(),
                                   O_RDONLY | O_DIRECTORY) :
                                -1;
          if (dir >= 0)
            {
              ::fsync(dir);
              ::close(dir);
            }
        }
      catch (const NumericalError &e)
        {
          failure = e.what();
        }
    failure = Utilities::MPI::broadcast(comm, failure, 0);
    if (!failure.empty())
      throw NumericalError(failure);
  }

  template class Checkpoint<2>;
  template class Checkpoint<3>;
} // namespace hfpd
