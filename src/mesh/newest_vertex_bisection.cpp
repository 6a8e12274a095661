#include "mesh/newest_vertex_bisection.hpp"

#include <fmt/core.h>

#include <algorithm>

#include "common/error.hpp"
#include "mesh/edge_lookup.hpp"
#include "mesh/edge_swap.hpp"
#include "mesh/refinement_edges.hpp"

namespace vesicle {

namespace {

// Reference coordinates of local vertex k of a triangle (fe/lagrange.hpp's P1 nodes).
Vec2 corner(int k) { return k == 0 ? Vec2(0, 0) : k == 1 ? Vec2(1, 0) : Vec2(0, 1); }

// The recursion depth beyond which the closure of one bisection is taken to loop (a defect of the
// history, not of the input): with matched refinement edges each step of a chain goes to a coarser
// generation, so chains are a few steps long.
constexpr int max_closure_depth = 10000;

}  // namespace

NewestVertexBisection::NewestVertexBisection(TriangleMesh base, const Points& vertices)
    : n_base_vertices_(base.n_vertices()), n_vertices_(base.n_vertices()) {
  VESICLE_CHECK(vertices.rows() >= base.n_vertices(),
                "newest-vertex bisection: " << base.n_vertices() << " vertex positions needed, got "
                                            << vertices.rows());
  base.check_closed_surface("newest-vertex bisection base mesh");
  const std::vector<int> refinement_edge = matching_refinement_edges(base, vertices);
  elements_.reserve(base.n_triangles());
  for (Index t = 0; t < base.n_triangles(); ++t) {
    const Triangle& tri = base.triangle(t);
    const int j = refinement_edge[t];
    Element e;
    e.v = {tri[(j + 2) % 3], tri[j], tri[(j + 1) % 3]};
    e.mesh_v = tri;
    elements_.push_back(e);
    roots_.push_back(t);
  }
  leaves_ = roots_;
  mesh_ = std::move(base);
}

std::vector<bool> NewestVertexBisection::marked_leaves(const std::vector<Index>& marked,
                                                       const char* operation) const {
  std::vector<bool> is_marked(elements_.size(), false);
  for (Index t : marked) {
    VESICLE_CHECK(t >= 0 && t < mesh_.n_triangles(), operation << ": marked triangle " << t
                                                               << " outside [0, "
                                                               << mesh_.n_triangles() << ")");
    is_marked[leaves_[t]] = true;
  }
  return is_marked;
}

void NewestVertexBisection::rebuild_mesh() {
  leaves_.clear();
  std::vector<Triangle> triangles;
  std::vector<Index> stack;
  for (auto root = roots_.rbegin(); root != roots_.rend(); ++root) stack.push_back(*root);
  while (!stack.empty()) {
    const Index e = stack.back();
    stack.pop_back();
    if (elements_[e].is_leaf()) {
      leaves_.push_back(e);
      triangles.push_back(elements_[e].mesh_v);
    } else {
      // A child replaced by a swap is gone (-1).
      for (int c = 1; c >= 0; --c) {
        if (elements_[e].children[c] >= 0) stack.push_back(elements_[e].children[c]);
      }
    }
  }
  mesh_ = TriangleMesh(n_vertices_, std::move(triangles));
}

MeshChange NewestVertexBisection::refine(const std::vector<Index>& marked) {
  const std::vector<bool> is_marked = marked_leaves(marked, "refine");
  const TriangleMesh old = mesh_;
  const Index old_n_vertices = n_vertices_;

  // Per element made in this call: the old triangle it lies in and its corners' reference
  // coordinates there, in the mesh's vertex order (an old leaf: the reference triangle itself).
  std::vector<Index> old_triangle(elements_.size(), -1);
  std::vector<std::array<Vec2, 3>> corners(elements_.size());
  for (Index t = 0; t < old.n_triangles(); ++t) {
    old_triangle[leaves_[t]] = t;
    corners[leaves_[t]] = {corner(0), corner(1), corner(2)};
  }
  auto corner_of = [&](Index e, Index vertex) {
    const Triangle& tri = elements_[e].mesh_v;
    return corners[e][tri[0] == vertex ? 0 : tri[1] == vertex ? 1 : 2];
  };
  std::vector<NodeOrigin> new_vertices;  // origin of vertex old_n_vertices + i

  // The (two) leaves on each edge of the leaf mesh, kept current through the bisections.
  std::unordered_map<std::uint64_t, std::array<Index, 2>> edge_leaves;
  edge_leaves.reserve(3 * old.n_edges());
  auto add = [&](Index a, Index b, Index e) {
    auto [it, inserted] = edge_leaves.try_emplace(edge_key(a, b), std::array<Index, 2>{e, -1});
    if (!inserted) it->second[1] = e;
  };
  auto swap_leaf = [&](Index a, Index b, Index from, Index to) {
    auto& pair = edge_leaves.at(edge_key(a, b));
    (pair[0] == from ? pair[0] : pair[1]) = to;
  };
  for (Index t = 0; t < old.n_triangles(); ++t) {
    const Triangle& tri = old.triangle(t);
    for (int j = 0; j < 3; ++j) add(tri[j], tri[(j + 1) % 3], leaves_[t]);
  }

  // Bisects leaf e at the new vertex m: children (m, v0, v1) and (m, v2, v0).
  auto split = [&](Index e, Index m) {
    const Element parent = elements_[e];
    const auto& [v0, v1, v2] = parent.v;
    const Vec2 xi_m = 0.5 * (corner_of(e, v1) + corner_of(e, v2));
    const std::array<Triangle, 2> child_v{Triangle{m, v0, v1}, Triangle{m, v2, v0}};
    for (int c = 0; c < 2; ++c) {
      const Index child = static_cast<Index>(elements_.size());
      Element element;
      element.v = element.mesh_v = child_v[c];
      element.parent = e;
      element.generation = parent.generation + 1;
      elements_.push_back(element);
      elements_[e].children[c] = child;
      elements_[e].bisected = true;
      old_triangle.push_back(old_triangle[e]);
      corners.push_back({xi_m, corner_of(e, child_v[c][1]), corner_of(e, child_v[c][2])});
    }
    const auto [c0, c1] = elements_[e].children;
    swap_leaf(v0, v1, e, c0);
    swap_leaf(v2, v0, e, c1);
    add(v1, m, c0);
    add(m, v2, c1);
    add(v0, m, c0);
    add(v0, m, c1);
    return xi_m;
  };

  // Bisects leaf e with the neighbour across its refinement edge, that neighbour first made
  // compatible (its refinement edge the same) by bisecting it, recursively.
  auto bisect = [&](auto& self, Index e, int depth) -> void {
    VESICLE_CHECK(depth < max_closure_depth,
                  "refine: the conforming closure of a bisection did not terminate");
    const Index a = elements_[e].v[1];
    const Index b = elements_[e].v[2];
    for (;;) {
      const auto& pair = edge_leaves.at(edge_key(a, b));
      const Index n = pair[0] == e ? pair[1] : pair[0];
      VESICLE_ASSERT(n >= 0);
      if (edge_key(elements_[n].v[1], elements_[n].v[2]) == edge_key(a, b)) break;
      self(self, n, depth + 1);
    }
    const auto pair = edge_leaves.at(edge_key(a, b));
    const Index m = n_vertices_++;
    midpoints_[edge_key(a, b)] = m;
    NodeOrigin origin;
    origin.old_triangle = old_triangle[e];
    const Index n = pair[0] == e ? pair[1] : pair[0];
    origin.xi = split(e, m);
    split(n, m);
    edge_leaves.erase(edge_key(a, b));
    new_vertices.push_back(origin);
  };
  for (Index t = 0; t < old.n_triangles(); ++t) {
    if (is_marked[leaves_[t]] && elements_[leaves_[t]].is_leaf()) bisect(bisect, leaves_[t], 0);
  }
  rebuild_mesh();

  MeshChange change{mesh_, std::vector<NodeOrigin>(mesh_.n_p2_nodes()), {}};
  const EdgeLookup old_edges(old);
  for (Index v = 0; v < n_vertices_; ++v) {
    if (v < old_n_vertices) {
      change.nodes[v].old_node = v;
    } else {
      change.nodes[v] = new_vertices[v - old_n_vertices];
    }
  }
  // A new vertex on an old edge is that edge's P2 node.
  for (const auto& [key, m] : midpoints_) {
    if (m < old_n_vertices) continue;
    const Index e =
        old_edges.find(static_cast<Index>(key >> 32), static_cast<Index>(key & 0xffffffffu));
    if (e >= 0) change.nodes[m].old_node = old_n_vertices + e;
  }
  change.triangles.resize(mesh_.n_triangles());
  for (Index t = 0; t < mesh_.n_triangles(); ++t) {
    const Index e = leaves_[t];
    change.triangles[t] = {old_triangle[e], corners[e]};
    const Triangle& tri = mesh_.triangle(t);
    for (int j = 0; j < 3; ++j) {
      NodeOrigin& node = change.nodes[mesh_.n_vertices() + mesh_.triangle_edge(t, j)];
      if (node.old_node >= 0 || node.old_triangle >= 0) continue;
      const Index old_edge = old_edges.find(tri[j], tri[(j + 1) % 3]);
      if (old_edge >= 0) {
        node.old_node = old_n_vertices + old_edge;
      } else {
        node.old_triangle = old_triangle[e];
        node.xi = 0.5 * (corners[e][j] + corners[e][(j + 1) % 3]);
      }
    }
  }
  return change;
}

MeshChange NewestVertexBisection::coarsen(const std::vector<Index>& marked, int min_generation) {
  std::vector<bool> is_marked = marked_leaves(marked, "coarsen");
  const TriangleMesh old = mesh_;
  const Index old_n_vertices = n_vertices_;

  // Merge, pass by pass, the two parents around a vertex m whose whole fan is their four marked
  // children (m their newest vertex); a merged parent above min_generation is marked for the next
  // pass.
  std::vector<bool> removed(old_n_vertices, false);
  std::unordered_map<std::uint64_t, Index> restored;  // restored edge -> its old midpoint vertex
  for (bool merged = true; merged;) {
    merged = false;
    std::vector<int> fan_size(n_vertices_, 0);
    std::vector<std::vector<Index>> parents(n_vertices_);
    for (Index t = 0; t < static_cast<Index>(leaves_.size()); ++t) {
      const Index e = leaves_[t];
      for (Index v : elements_[e].v) ++fan_size[v];
      const Index p = elements_[e].parent;
      if (p < 0 || elements_[p].children[0] != e) continue;
      const Index sibling = elements_[p].children[1];
      if (sibling >= 0 && is_marked[e] && elements_[sibling].is_leaf() && is_marked[sibling]) {
        parents[elements_[e].v[0]].push_back(p);
      }
    }
    for (Index m = n_base_vertices_; m < n_vertices_; ++m) {
      if (removed[m] || fan_size[m] != 4 || parents[m].size() != 2) continue;
      for (Index p : parents[m]) {
        for (Index c : elements_[p].children) elements_[c].alive = false;
        elements_[p].children = {-1, -1};
        elements_[p].bisected = false;
        is_marked[p] = elements_[p].generation > min_generation;
      }
      const Element& p = elements_[parents[m][0]];
      midpoints_.erase(edge_key(p.v[1], p.v[2]));
      restored[edge_key(p.v[1], p.v[2])] = m;
      removed[m] = true;
      merged = true;
    }
    if (merged) {
      leaves_.clear();
      for (Index e = 0; e < static_cast<Index>(elements_.size()); ++e) {
        if (elements_[e].alive && elements_[e].is_leaf()) leaves_.push_back(e);
      }
    }
  }

  // Compact: surviving vertices keep their order; elements renumbered root by root.
  std::vector<Index> new_vertex(old_n_vertices, -1);
  std::vector<Index> old_vertex;
  for (Index v = 0; v < old_n_vertices; ++v) {
    if (!removed[v]) {
      new_vertex[v] = static_cast<Index>(old_vertex.size());
      old_vertex.push_back(v);
    }
  }
  std::vector<Element> kept;
  std::vector<Index> new_element(elements_.size(), -1);
  for (Index e = 0; e < static_cast<Index>(elements_.size()); ++e) {
    if (!elements_[e].alive) continue;
    new_element[e] = static_cast<Index>(kept.size());
    kept.push_back(elements_[e]);
  }
  for (Element& e : kept) {
    for (Index& v : e.v) v = new_vertex[v];
    for (Index& v : e.mesh_v) v = new_vertex[v];
    if (e.parent >= 0) e.parent = new_element[e.parent];
    for (Index& c : e.children) c = c >= 0 ? new_element[c] : -1;
  }
  elements_ = std::move(kept);
  for (Index& root : roots_) root = new_element[root];
  std::unordered_map<std::uint64_t, Index> midpoints;
  for (const auto& [key, m] : midpoints_) {
    midpoints[edge_key(new_vertex[key >> 32], new_vertex[key & 0xffffffffu])] = new_vertex[m];
  }
  midpoints_ = std::move(midpoints);
  n_vertices_ = static_cast<Index>(old_vertex.size());
  rebuild_mesh();

  // Every node of the coarse mesh is a node of the fine one: a vertex, an edge of a child, or the
  // midpoint vertex of a restored edge.
  MeshChange change{mesh_, std::vector<NodeOrigin>(mesh_.n_p2_nodes()), {}};
  const EdgeLookup old_edges(old);
  for (Index v = 0; v < n_vertices_; ++v) change.nodes[v].old_node = old_vertex[v];
  for (Index e = 0; e < mesh_.n_edges(); ++e) {
    const Index a = old_vertex[mesh_.edge(e)[0]];
    const Index b = old_vertex[mesh_.edge(e)[1]];
    const Index old_edge = old_edges.find(a, b);
    change.nodes[n_vertices_ + e].old_node =
        old_edge >= 0 ? old_n_vertices + old_edge : restored.at(edge_key(a, b));
  }
  return change;
}

MeshChange NewestVertexBisection::swap_edges(const std::vector<Index>& edges,
                                             const Points& vertices) {
  const MeshChange swapped = vesicle::swap_edges(mesh_, vertices, edges);
  for (Index edge : edges) {
    // vesicle::swap_edges keeps the triangle indices of the pair, which share the new diagonal.
    const auto pair = mesh_.edge_triangles(edge);
    const int generation = std::min(generation_of(pair[0]), generation_of(pair[1]));
    const Triangle& a = swapped.mesh.triangle(pair[0]);
    const Triangle& b = swapped.mesh.triangle(pair[1]);
    for (Index t : pair) {
      const Index old = leaves_[t];
      elements_[old].alive = false;
      const Index parent = elements_[old].parent;
      if (parent >= 0) {
        for (Index& c : elements_[parent].children) c = c == old ? -1 : c;
      }
      Element root;
      root.mesh_v = swapped.mesh.triangle(t);
      // The vertex not on the diagonal first: the diagonal is the refinement edge of both.
      const Triangle& other = t == pair[0] ? b : a;
      int j = 0;
      while (std::find(other.begin(), other.end(), root.mesh_v[j]) != other.end()) ++j;
      root.v = {root.mesh_v[j], root.mesh_v[(j + 1) % 3], root.mesh_v[(j + 2) % 3]};
      root.generation = generation;
      roots_.push_back(static_cast<Index>(elements_.size()));
      elements_.push_back(root);
    }
  }
  std::erase_if(roots_, [&](Index e) { return !elements_[e].alive; });
  rebuild_mesh();
  // The swapped mesh is this one up to the order of the triangles: match the edges by vertices.
  MeshChange change{mesh_, std::vector<NodeOrigin>(mesh_.n_p2_nodes()), {}};
  const EdgeLookup swapped_edges(swapped.mesh);
  for (Index v = 0; v < n_vertices_; ++v) change.nodes[v] = swapped.nodes[v];
  for (Index e = 0; e < mesh_.n_edges(); ++e) {
    const Index s = swapped_edges.find(mesh_.edge(e)[0], mesh_.edge(e)[1]);
    change.nodes[n_vertices_ + e] = swapped.nodes[n_vertices_ + s];
  }
  return change;
}

// history(): a format tag, the counts, then per element v, mesh_v, parent, children, generation,
// bisected, alive; the roots; the midpoints as (edge key, vertex) pairs in key order. The leaves
// and the leaf mesh follow from these (rebuild_mesh).
namespace {
constexpr std::int64_t history_format = 1;
constexpr std::size_t element_record = 12;
}  // namespace

std::vector<std::int64_t> NewestVertexBisection::history() const {
  std::vector<std::int64_t> h{history_format,
                              n_base_vertices_,
                              n_vertices_,
                              static_cast<std::int64_t>(elements_.size()),
                              static_cast<std::int64_t>(roots_.size()),
                              static_cast<std::int64_t>(midpoints_.size())};
  for (const Element& e : elements_) {
    h.insert(h.end(), e.v.begin(), e.v.end());
    h.insert(h.end(), e.mesh_v.begin(), e.mesh_v.end());
    h.insert(h.end(), {e.parent, e.children[0], e.children[1], e.generation,
                       static_cast<std::int64_t>(e.bisected), static_cast<std::int64_t>(e.alive)});
  }
  h.insert(h.end(), roots_.begin(), roots_.end());
  std::vector<std::pair<std::uint64_t, Index>> midpoints(midpoints_.begin(), midpoints_.end());
  std::sort(midpoints.begin(), midpoints.end());
  for (const auto& [key, m] : midpoints) {
    h.push_back(static_cast<std::int64_t>(key));
    h.push_back(m);
  }
  return h;
}

NewestVertexBisection NewestVertexBisection::from_history(const std::vector<std::int64_t>& h,
                                                          const std::string& what) {
  const auto fail = [&](const std::string& problem) {
    VESICLE_THROW(what << ": not a bisection history (" << problem << ")");
  };
  if (h.size() < 6 || h[0] != history_format) fail("unknown format");
  NewestVertexBisection b;
  b.n_base_vertices_ = h[1];
  b.n_vertices_ = h[2];
  const auto n_elements = static_cast<std::size_t>(h[3]);
  const auto n_roots = static_cast<std::size_t>(h[4]);
  const auto n_midpoints = static_cast<std::size_t>(h[5]);
  if (h[3] < 0 || h[4] < 0 || h[5] < 0 ||
      h.size() != 6 + element_record * n_elements + n_roots + 2 * n_midpoints) {
    fail(fmt::format("{} integers do not match the counts", h.size()));
  }
  if (b.n_base_vertices_ < 3 || b.n_vertices_ < b.n_base_vertices_) fail("vertex counts");
  const auto vertex = [&](std::int64_t v) {
    if (v < 0 || v >= b.n_vertices_) fail(fmt::format("vertex {} out of range", v));
    return static_cast<Index>(v);
  };
  const auto element = [&](std::int64_t e, bool optional) {
    if ((optional && e == -1)) return Index{-1};
    if (e < 0 || e >= h[3]) fail(fmt::format("element {} out of range", e));
    return static_cast<Index>(e);
  };
  std::size_t k = 6;
  b.elements_.resize(n_elements);
  for (Element& e : b.elements_) {
    for (Index& v : e.v) v = vertex(h[k++]);
    for (Index& v : e.mesh_v) v = vertex(h[k++]);
    e.parent = element(h[k++], true);
    for (Index& c : e.children) c = element(h[k++], true);
    e.generation = static_cast<int>(h[k++]);
    e.bisected = h[k++] != 0;
    e.alive = h[k++] != 0;
  }
  for (std::size_t r = 0; r < n_roots; ++r) b.roots_.push_back(element(h[k++], false));
  for (std::size_t m = 0; m < n_midpoints; ++m) {
    const auto key = static_cast<std::uint64_t>(h[k++]);
    b.midpoints_[key] = vertex(h[k++]);
  }
  b.rebuild_mesh();
  b.mesh_.check_closed_surface(what);
  return b;
}

}  // namespace vesicle
