// The GTSOM's checkpoint: Gtsom::save and Gtsom::load (kept apart from the dynamics in
// gtsom.cpp), one checksummed frame that load() checks field by field.
#include <algorithm>
#include <cmath>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>

#include "detail/binary_io.hpp"
#include "detail/fields.hpp"
#include "gtsom_nav/gtsom.hpp"

namespace gtsom_nav {

namespace {
namespace io = detail::io;
constexpr const char* kTag = "GTSOM";
// 2: one frame (tag, version, length, payload, checksum over the whole frame).
// 3: keep_last_edge and novelty_steps, and the run of novel steps.
// 4: edge_aging.
constexpr std::uint32_t kVersion = 4;
// The most unit ids (units inserted over the network's life) a checkpoint may claim.
constexpr std::int64_t kMaxLoadedUnitIds = std::int64_t{1} << 26;

void write_vec(std::ostream& os, const Eigen::VectorXd& v) {
  io::write_vector(os, std::vector<double>(v.data(), v.data() + v.size()));
}

Eigen::VectorXd read_vec(std::istream& is, const char* what, Eigen::Index expected) {
  const auto v = io::read_vector<double>(is, what);
  if (static_cast<Eigen::Index>(v.size()) != expected) {
    throw std::runtime_error(std::string("GTSOM checkpoint corrupt: size of ") + what);
  }
  return Eigen::Map<const Eigen::VectorXd>(v.data(), expected);
}
}  // namespace

void Gtsom::save(std::ostream& stream) const {
  std::ostringstream os(std::ios::binary);
  io::write_pod(os, input_dim_);
  detail::write_fields(os, params_);
  write_vec(os, xbar_);
  write_vec(os, y_);
  write_vec(os, z_);
  const int n = n_units();
  io::write_pod(os, n);
  for (int i = 0; i < n; ++i) {
    write_vec(os, weights_.row(i).transpose());
    io::write_pod(os, hab_[i]);
    io::write_pod(os, min_hab_[i]);
    io::write_pod(os, born_[i]);
    io::write_pod(os, ids_[i]);
    io::write_vector(os, adj_[i]);
  }
  io::write_pod(os, next_id_);
  io::write_pod(os, p_);
  io::write_pod(os, steps_);
  io::write_pod(os, novel_run_);
  io::write_frame(stream, kTag, kVersion, os.str());
  if (!stream) throw std::runtime_error("Gtsom.save: write failed");
}

Gtsom Gtsom::load(std::istream& stream) try {
  const std::string payload = io::read_frame(stream, kTag, kVersion);
  std::istringstream is(payload, std::ios::binary);
  const int input_dim = io::read_pod<int>(is, "input_dim");
  // The payload holds 3 vectors of input_dim doubles: refused before the constructor allocates.
  if (input_dim < 1 || static_cast<std::uint64_t>(input_dim) > payload.size() / 24) {
    throw std::runtime_error("GTSOM checkpoint corrupt: input_dim " + std::to_string(input_dim));
  }
  GtsomParams params;
  detail::read_fields(is, params);
  Gtsom g(input_dim, params);  // validates both
  g.xbar_ = read_vec(is, "memory integrator", input_dim);
  g.y_ = read_vec(is, "memory output", input_dim);
  g.z_ = read_vec(is, "input", g.weight_dim_);
  const int n = io::read_pod<int>(is, "n_units");
  if (n < 0 || n > (1 << 24)) throw std::runtime_error("GTSOM checkpoint corrupt: n_units");
  std::vector<std::vector<Edge>> adj;
  for (int i = 0; i < n; ++i) {
    const Eigen::VectorXd w = read_vec(is, "weights", g.weight_dim_);
    g.add_unit(w);
    g.hab_[i] = io::read_pod<double>(is, "habituation");
    g.min_hab_[i] = io::read_pod<double>(is, "lowest habituation");
    g.born_[i] = io::read_pod<std::int64_t>(is, "birth step");
    g.ids_[i] = io::read_pod<UnitId>(is, "id");
    adj.push_back(io::read_vector<Edge>(is, "edges", static_cast<std::uint64_t>(n)));
    // Finite, and the lowest habituation so far is at most the current one.
    if (!(std::isfinite(g.hab_[i]) && std::isfinite(g.min_hab_[i]) && g.min_hab_[i] <= g.hab_[i])) {
      throw std::runtime_error("GTSOM checkpoint corrupt: habituation");
    }
  }
  g.next_id_ = io::read_pod<UnitId>(is, "next_id");
  g.p_ = io::read_pod<double>(is, "p");
  g.steps_ = io::read_pod<std::int64_t>(is, "steps");
  g.novel_run_ = io::read_pod<int>(is, "run of novel steps");
  // A step inserts one unit at most, so next_id <= steps; the id index (next_id ints, not in
  // the checkpoint) is capped at kMaxLoadedUnitIds so a corrupt pair cannot allocate gigabytes.
  if (g.next_id_ < n || g.next_id_ > g.steps_ || g.next_id_ > kMaxLoadedUnitIds ||
      !(g.p_ >= 0.0 && std::isfinite(g.p_)) || g.novel_run_ < 0 ||
      g.novel_run_ > params.novelty_steps) {
    throw std::runtime_error("GTSOM checkpoint corrupt: next_id, steps, p or the novelty run");
  }
  g.index_of_id_.assign(static_cast<std::size_t>(g.next_id_), -1);
  for (int i = 0; i < n; ++i) {
    const UnitId id = g.ids_[i];
    if (id < 0 || id >= g.next_id_ || g.index_of_id_[id] != -1 || g.born_[i] < 0 ||
        g.born_[i] > g.steps_) {
      throw std::runtime_error("GTSOM checkpoint corrupt: unit ids");
    }
    g.index_of_id_[id] = i;
    // Each edge is stored once at both ends with one age: step() dereferences the other end's
    // copy (find_edge(e.to, v)->age).
    for (const Edge& e : adj[i]) {
      if (e.to < 0 || e.to >= n || e.to == i || e.age < 0 ||
          std::count_if(
              adj[e.to].begin(), adj[e.to].end(),
              [&](const Edge& b) { return b.to == i && b.age == e.age; }) != 1 ||
          std::count_if(
              adj[i].begin(), adj[i].end(), [&](const Edge& b) { return b.to == e.to; }) != 1)
        throw std::runtime_error("GTSOM checkpoint corrupt: edges");
    }
  }
  g.adj_ = std::move(adj);
  g.groups_valid_ = false;  // group_of computes the components of the graph read
  io::expect_end(is, kTag);
  return g;
} catch (const std::logic_error& e) {
  // A value the constructor refuses (a parameter, input_dim): corrupt, as every other field.
  io::corrupt(std::string(kTag) + ": " + e.what());
}

}  // namespace gtsom_nav
