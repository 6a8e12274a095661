#include "mesh/refinement_edges.hpp"

#include <algorithm>
#include <numeric>
#include <queue>

#include "common/error.hpp"

namespace vesicle {

namespace {

// Maximum matching in the dual graph (triangles, adjacent across edges) by Edmonds' blossom
// algorithm, starting from `match` (a matching; -1 = unmatched).
class BlossomMatching {
 public:
  BlossomMatching(const TriangleMesh& mesh, std::vector<Index>& match)
      : mesh_(mesh),
        match_(match),
        n_(mesh.n_triangles()),
        parent_(n_),
        base_(n_),
        used_(n_),
        blossom_(n_) {}

  void augment_all() {
    for (Index root = 0; root < n_; ++root) {
      if (match_[root] >= 0) continue;
      Index v = find_augmenting_path(root);
      while (v >= 0) {  // flip the path root ... v
        const Index pv = parent_[v];
        const Index ppv = match_[pv];
        match_[v] = pv;
        match_[pv] = v;
        v = ppv;
      }
    }
  }

 private:
  Index neighbour(Index t, int j) const {
    const auto& pair = mesh_.edge_triangles(mesh_.triangle_edge(t, j));
    return pair[0] == t ? pair[1] : pair[0];
  }

  Index lowest_common_ancestor(Index a, Index b) {
    std::vector<bool> seen(n_, false);
    for (;;) {
      a = base_[a];
      seen[a] = true;
      if (match_[a] < 0) break;
      a = parent_[match_[a]];
    }
    for (;;) {
      b = base_[b];
      if (seen[b]) return b;
      b = parent_[match_[b]];
    }
  }

  void mark_path(Index v, Index b, Index child) {
    while (base_[v] != b) {
      blossom_[base_[v]] = blossom_[base_[match_[v]]] = true;
      parent_[v] = child;
      child = match_[v];
      v = parent_[match_[v]];
    }
  }

  Index find_augmenting_path(Index root) {
    std::fill(used_.begin(), used_.end(), false);
    std::fill(parent_.begin(), parent_.end(), -1);
    std::iota(base_.begin(), base_.end(), 0);
    used_[root] = true;
    std::queue<Index> queue;
    queue.push(root);
    while (!queue.empty()) {
      const Index v = queue.front();
      queue.pop();
      for (int j = 0; j < 3; ++j) {
        const Index to = neighbour(v, j);
        if (base_[v] == base_[to] || match_[v] == to) continue;
        if (to == root || (match_[to] >= 0 && parent_[match_[to]] >= 0)) {
          const Index b = lowest_common_ancestor(v, to);
          std::fill(blossom_.begin(), blossom_.end(), false);
          mark_path(v, b, to);
          mark_path(to, b, v);
          for (Index i = 0; i < n_; ++i) {
            if (!blossom_[base_[i]]) continue;
            base_[i] = b;
            if (!used_[i]) {
              used_[i] = true;
              queue.push(i);
            }
          }
        } else if (parent_[to] < 0) {
          parent_[to] = v;
          if (match_[to] < 0) return to;
          used_[match_[to]] = true;
          queue.push(match_[to]);
        }
      }
    }
    return -1;
  }

  const TriangleMesh& mesh_;
  std::vector<Index>& match_;
  Index n_;
  std::vector<Index> parent_, base_;
  std::vector<bool> used_, blossom_;
};

}  // namespace

std::vector<int> matching_refinement_edges(const TriangleMesh& mesh, const Points& vertices) {
  VESICLE_CHECK(vertices.rows() >= mesh.n_vertices(),
                "refinement edges: " << mesh.n_vertices() << " vertex positions needed, got "
                                     << vertices.rows());
  auto length = [&](Index e) {
    return (vertices.row(mesh.edge(e)[1]) - vertices.row(mesh.edge(e)[0])).norm();
  };
  // Longest first; near-equal lengths (round-off on a symmetric mesh) by edge index.
  std::vector<Index> order(mesh.n_edges());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](Index a, Index b) {
    const Real la = length(a);
    const Real lb = length(b);
    return std::abs(la - lb) > 1e-12 * std::max(la, lb) && la > lb;
  });
  std::vector<Index> match(mesh.n_triangles(), -1);
  for (Index e : order) {
    const auto& pair = mesh.edge_triangles(e);
    if (pair.size() == 2 && match[pair[0]] < 0 && match[pair[1]] < 0) {
      match[pair[0]] = pair[1];
      match[pair[1]] = pair[0];
    }
  }
  BlossomMatching(mesh, match).augment_all();

  std::vector<int> refinement_edge(mesh.n_triangles(), 0);
  for (Index t = 0; t < mesh.n_triangles(); ++t) {
    int best = 0;
    for (int j = 0; j < 3; ++j) {
      const Index e = mesh.triangle_edge(t, j);
      const auto& pair = mesh.edge_triangles(e);
      const Index other = pair[0] == t ? pair[1] : pair[0];
      if (match[t] >= 0 ? other == match[t] : length(e) > length(mesh.triangle_edge(t, best))) {
        best = j;
      }
    }
    refinement_edge[t] = best;
  }
  return refinement_edge;
}

}  // namespace vesicle
