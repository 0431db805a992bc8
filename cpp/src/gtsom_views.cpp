// The network's read-only views: its weights, habituations, edges, neighbours and groups (the
// dynamics: gtsom.cpp).
#include <algorithm>
#include <utility>
#include <vector>

#include "gtsom_nav/gtsom.hpp"

namespace gtsom_nav {

int Gtsom::n_edges() const {
  std::size_t total = 0;
  for (const auto& list : adj_) total += list.size();
  return static_cast<int>(total / 2);
}

Eigen::MatrixXd Gtsom::weights() const { return weights_.topRows(n_units()); }

Eigen::VectorXd Gtsom::habituation() const { return hab_.head(n_units()); }

Gtsom::EdgeList Gtsom::edges() const {
  std::vector<std::pair<std::pair<UnitId, UnitId>, int>> all;
  for (int i = 0; i < n_units(); ++i) {
    for (const Edge& e : adj_[i]) {
      if (ids_[i] < ids_[e.to]) all.push_back({{ids_[i], ids_[e.to]}, e.age});
    }
  }
  std::sort(all.begin(), all.end());
  EdgeList out;
  out.endpoints.reserve(all.size());
  out.ages.reserve(all.size());
  for (const auto& [ends, age] : all) {
    out.endpoints.push_back(ends);
    out.ages.push_back(age);
  }
  return out;
}

Eigen::VectorXd Gtsom::weight(UnitId id) const { return weights_.row(index_of(id)).transpose(); }

std::vector<UnitId> Gtsom::neighbours(UnitId id) const {
  std::vector<UnitId> out;
  for (const Edge& e : adj_[index_of(id)]) out.push_back(ids_[e.to]);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::vector<UnitId>> Gtsom::groups() const {
  const int n = n_units();
  std::vector<char> seen(n, 0);
  std::vector<std::vector<UnitId>> out;
  std::vector<int> stack;
  for (int start = 0; start < n; ++start) {
    if (seen[start]) continue;
    std::vector<UnitId> group;
    stack.push_back(start);
    seen[start] = 1;
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      group.push_back(ids_[i]);
      for (const Edge& e : adj_[i]) {
        if (!seen[e.to]) {
          seen[e.to] = 1;
          stack.push_back(e.to);
        }
      }
    }
    std::sort(group.begin(), group.end());
    out.push_back(std::move(group));
  }
  std::sort(out.begin(), out.end(),
            [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return out;
}

void Gtsom::compute_groups() const {
  // One walk over every unit and edge: O(units + edges), once per change of the graph.
  const int n = n_units();
  group_of_index_.assign(static_cast<std::size_t>(n), -1);
  group_members_.clear();
  std::vector<int> stack;
  for (int start = 0; start < n; ++start) {
    if (group_of_index_[start] >= 0) continue;
    const int label = static_cast<int>(group_members_.size());
    std::vector<UnitId>& members = group_members_.emplace_back();
    group_of_index_[start] = label;
    stack.push_back(start);
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      members.push_back(ids_[i]);
      for (const Edge& e : adj_[i]) {
        if (group_of_index_[e.to] < 0) {
          group_of_index_[e.to] = label;
          stack.push_back(e.to);
        }
      }
    }
    std::sort(members.begin(), members.end());
  }
  groups_valid_ = true;
}

void Gtsom::group_of(UnitId id, std::vector<UnitId>& out) const {
  const int index = index_of(id);
  if (!groups_valid_) compute_groups();
  const std::vector<UnitId>& members = group_members_[group_of_index_[index]];
  out.assign(members.begin(), members.end());
}

std::vector<UnitId> Gtsom::group_of(UnitId id) const {
  std::vector<UnitId> out;
  group_of(id, out);
  return out;
}

std::vector<int> Gtsom::group_labels() const {
  const auto gs = groups();
  std::vector<int> labels(n_units(), -1);
  for (std::size_t g = 0; g < gs.size(); ++g) {
    for (UnitId id : gs[g]) labels[index_of_id_[id]] = static_cast<int>(g);
  }
  return labels;
}

}  // namespace gtsom_nav
