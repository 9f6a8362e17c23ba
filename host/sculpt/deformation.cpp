#include "host/sculpt/deformation.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "host/sculpt/parallel_for.h"
#include "host/sculpt/update_normals.h"

namespace ballmouse::sculpt {
namespace {

glm::dvec3 as_dvec3(const Point& p) {
  return {p[0], p[1], p[2]};
}
Point as_point(const glm::dvec3& v) {
  return {static_cast<float>(v.x), static_cast<float>(v.y), static_cast<float>(v.z)};
}
glm::vec3 load(const float* p) {
  return {p[0], p[1], p[2]};
}
void store_normalized(const glm::vec3& n, float* out) {
  const float length_squared = n.x * n.x + n.y * n.y + n.z * n.z;
  const float inverse = length_squared > 0.0f ? 1.0f / std::sqrt(length_squared) : 0.0f;
  out[0] = n.x * inverse;
  out[1] = n.y * inverse;
  out[2] = n.z * inverse;
}

// Per vertex: the coefficients a_i of A and b_i of R(A) in t_i = p_i + a_i A + b_i R(A).
struct Weights {
  std::vector<float> toward_offset;
  std::vector<float> toward_mirror;
};

// The drivers of the deformation and how each vertex moves; fills weights (dense, per vertex).
void assign_weights(const Mesh& mesh, const SpatialIndex& index, std::vector<uint32_t> selection,
                    uint32_t apex, Falloff falloff, const std::optional<MirrorPlane>& mirror,
                    Weights& weights, size_t& unmatched) {
  const Point* points = mesh.points();
  const size_t vertex_count = mesh.n_vertices();
  weights.toward_offset.assign(vertex_count, 0.0f);
  if (mirror) weights.toward_mirror.assign(vertex_count, 0.0f);
  // The selection as a set with the apex in it; a selection of the session comes ascending.
  if (!std::is_sorted(selection.begin(), selection.end()))
    std::sort(selection.begin(), selection.end());
  selection.erase(std::unique(selection.begin(), selection.end()), selection.end());
  if (const auto at = std::lower_bound(selection.begin(), selection.end(), apex);
      at == selection.end() || *at != apex)
    selection.insert(at, apex);
  const glm::dvec3 apex_rest = as_dvec3(points[apex]);

  std::vector<uint32_t> drivers;
  double tolerance = 0.0;
  int apex_side = 1;
  auto side_of = [&](uint32_t v) {
    const double distance = mirror->signed_distance(as_dvec3(points[v]));
    return std::fabs(distance) <= tolerance ? 0 : (distance > 0.0 ? 1 : -1);
  };
  if (!mirror) {
    drivers = std::move(selection);
  } else {
    tolerance = mirror_tolerance(index);
    apex_side = side_of(apex) == 0 ? 1 : side_of(apex);
    // The selection mirrored onto the apex's side.
    for (const uint32_t v : selection) {
      if (side_of(v) != -apex_side) {
        drivers.push_back(v);
      } else if (const auto partner = mirror_partner(points, index, *mirror, tolerance, v)) {
        drivers.push_back(*partner);
      } else {
        ++unmatched;
      }
    }
    std::sort(drivers.begin(), drivers.end());
    drivers.erase(std::unique(drivers.begin(), drivers.end()), drivers.end());
  }

  auto distance = [&](uint32_t v) { return glm::length(as_dvec3(points[v]) - apex_rest); };
  // The largest distance, each thread's part first (a maximum does not depend on the order).
  std::vector<double> part_max(parallel_part_count(drivers.size()), 0.0);
  parallel_parts(drivers.size(), [&](size_t part, size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k)
      part_max[part] = std::max(part_max[part], distance(drivers[k]));
  });
  const double r_max = *std::max_element(part_max.begin(), part_max.end());
  // r_max = 0: everything at the apex's position moves by A (docs/sculpting.md §1.5).
  auto weight_of = [&](uint32_t v) {
    const double r = r_max > 0.0 ? distance(v) / r_max : 0.0;
    return static_cast<float>(falloff_weight(falloff, r));
  };
  if (!mirror) {
    parallel_for(drivers.size(), [&](size_t begin, size_t end) {
      for (size_t k = begin; k < end; ++k)
        weights.toward_offset[drivers[k]] = weight_of(drivers[k]);
    });
    return;
  }
  for (const uint32_t v : drivers) {
    const float w = weight_of(v);
    if (side_of(v) == 0) {  // slides within the plane: w (A + R(A)) / 2
      weights.toward_offset[v] = w / 2.0f;
      weights.toward_mirror[v] = w / 2.0f;
      continue;
    }
    weights.toward_offset[v] = w;
    if (const auto partner = mirror_partner(points, index, *mirror, tolerance, v);
        partner && *partner != v && side_of(*partner) == -apex_side) {
      weights.toward_mirror[*partner] = w;
    } else {
      ++unmatched;
    }
  }
}

// The normal terms of one vertex: the sum over its faces' fan triangles of
// e1 x e2, (beta e1 - alpha e2), (beta' e1 - alpha' e2) and (alpha beta' - alpha' beta).
struct NormalTerms {
  glm::dvec3 base{0.0};
  glm::dvec3 slope{0.0};
  glm::dvec3 mirror_slope{0.0};
  double cross = 0.0;
};

NormalTerms normal_terms(const Point* points, const MeshAdjacency& adjacency,
                         const Weights& weights, uint32_t vertex) {
  NormalTerms terms;
  const bool mirrored = !weights.toward_mirror.empty();
  for (uint32_t k = adjacency.vertex_face_offsets[vertex];
       k < adjacency.vertex_face_offsets[vertex + 1]; ++k) {
    const uint32_t face = adjacency.vertex_faces[k];
    const uint32_t* v = adjacency.face_vertices.data() + adjacency.face_offsets[face];
    const uint32_t count = adjacency.face_offsets[face + 1] - adjacency.face_offsets[face];
    const glm::dvec3 origin = as_dvec3(points[v[0]]);
    const double a0 = weights.toward_offset[v[0]];
    const double b0 = mirrored ? weights.toward_mirror[v[0]] : 0.0;
    for (uint32_t j = 1; j + 1 < count; ++j) {
      const glm::dvec3 e1 = as_dvec3(points[v[j]]) - origin;
      const glm::dvec3 e2 = as_dvec3(points[v[j + 1]]) - origin;
      const double alpha = weights.toward_offset[v[j]] - a0;
      const double beta = weights.toward_offset[v[j + 1]] - a0;
      terms.base += glm::cross(e1, e2);
      terms.slope += beta * e1 - alpha * e2;
      if (mirrored) {
        const double alpha_m = weights.toward_mirror[v[j]] - b0;
        const double beta_m = weights.toward_mirror[v[j + 1]] - b0;
        terms.mirror_slope += beta_m * e1 - alpha_m * e2;
        terms.cross += alpha * beta_m - alpha_m * beta;
      }
    }
  }
  return terms;
}

std::vector<Deformation::Run> runs_of(const std::vector<uint32_t>& ascending) {
  std::vector<Deformation::Run> runs;
  for (const uint32_t v : ascending) {
    if (!runs.empty() && runs.back().first_vertex + runs.back().count == v)
      ++runs.back().count;
    else
      runs.push_back({v, 1});
  }
  return runs;
}

const float* floats(const std::vector<Point>& points) {
  return points.empty() ? nullptr : points.front().data();
}

// The update loops, written on plain floats with nothing in them but arithmetic so that the
// compiler vectorises them: t = p + w A; n = normalise(N0 + C x A).
void move_run(size_t count, const float* __restrict p, const float* __restrict w,
              const glm::vec3& a, float* __restrict t) {
  const float ax = a.x;
  const float ay = a.y;
  const float az = a.z;
  for (size_t j = 0; j < count; ++j) {
    t[3 * j] = p[3 * j] + w[j] * ax;
    t[3 * j + 1] = p[3 * j + 1] + w[j] * ay;
    t[3 * j + 2] = p[3 * j + 2] + w[j] * az;
  }
}

void move_run_mirrored(size_t count, const float* __restrict p, const float* __restrict w,
                       const float* __restrict m, const glm::vec3& a, const glm::vec3& r,
                       float* __restrict t) {
  for (size_t j = 0; j < count; ++j) {
    t[3 * j] = p[3 * j] + w[j] * a.x + m[j] * r.x;
    t[3 * j + 1] = p[3 * j + 1] + w[j] * a.y + m[j] * r.y;
    t[3 * j + 2] = p[3 * j + 2] + w[j] * a.z + m[j] * r.z;
  }
}

void shade_run(size_t count, const float* __restrict b, const float* __restrict c,
               const glm::vec3& a, float* __restrict n) {
  const float ax = a.x;
  const float ay = a.y;
  const float az = a.z;
  for (size_t j = 0; j < count; ++j) {
    const float x = b[3 * j] + (c[3 * j + 1] * az - c[3 * j + 2] * ay);
    const float y = b[3 * j + 1] + (c[3 * j + 2] * ax - c[3 * j] * az);
    const float z = b[3 * j + 2] + (c[3 * j] * ay - c[3 * j + 1] * ax);
    const float length_squared = x * x + y * y + z * z;
    const float inverse = length_squared > 0.0f ? 1.0f / std::sqrt(length_squared) : 0.0f;
    n[3 * j] = x * inverse;
    n[3 * j + 1] = y * inverse;
    n[3 * j + 2] = z * inverse;
  }
}

}  // namespace

Deformation begin_deformation(const Mesh& mesh, const MeshAdjacency& adjacency,
                              const SpatialIndex& index, const std::vector<uint32_t>& selection,
                              uint32_t apex, Falloff falloff,
                              const std::optional<MirrorPlane>& mirror) {
  Deformation deformation;
  deformation.apex = apex;
  deformation.mirror = mirror;
  const Point* points = mesh.points();
  deformation.apex_rest = as_dvec3(points[apex]);

  Weights weights;
  assign_weights(mesh, index, selection, apex, falloff, mirror, weights,
                 deformation.unmatched_mirror_vertices);
  const size_t moved_count =
      std::count_if(weights.toward_offset.begin(), weights.toward_offset.end(),
                    [](float w) { return w != 0.0f; }) +
      (mirror ? weights.toward_offset.size() : 0);
  deformation.moved.reserve(moved_count);
  deformation.rest.reserve(moved_count);
  deformation.weight.reserve(moved_count);
  for (uint32_t v = 0; v < weights.toward_offset.size(); ++v) {
    const float mirror_weight = mirror ? weights.toward_mirror[v] : 0.0f;
    if (weights.toward_offset[v] == 0.0f && mirror_weight == 0.0f) continue;
    deformation.moved.push_back(v);
    deformation.rest.push_back(points[v]);
    deformation.weight.push_back(weights.toward_offset[v]);
    if (mirror) deformation.mirror_weight.push_back(mirror_weight);
  }

  const Normal* normals = mesh.vertex_normals();
  deformation.shaded = normal_region(adjacency, deformation.moved);
  const size_t shaded_count = deformation.shaded.size();
  deformation.rest_normals.resize(shaded_count);
  deformation.normal_base.resize(shaded_count);
  deformation.normal_slope.resize(shaded_count);
  if (mirror) {
    deformation.normal_mirror_slope.resize(shaded_count);
    deformation.normal_cross.resize(shaded_count);
  }
  parallel_for(shaded_count, [&](size_t begin, size_t end) {
    for (size_t k = begin; k < end; ++k) {
      const uint32_t v = deformation.shaded[k];
      const NormalTerms terms = normal_terms(points, adjacency, weights, v);
      deformation.rest_normals[k] = normals[v];
      deformation.normal_base[k] = as_point(terms.base);
      deformation.normal_slope[k] = as_point(terms.slope);
      if (mirror) {
        deformation.normal_mirror_slope[k] = as_point(terms.mirror_slope);
        deformation.normal_cross[k] = static_cast<float>(terms.cross);
      }
    }
  });
  deformation.moved_runs = runs_of(deformation.moved);
  deformation.shaded_runs = runs_of(deformation.shaded);
  return deformation;
}

void set_deformation_offset(const glm::dvec3& offset, Deformation& deformation, Mesh& mesh) {
  deformation.offset = offset;
  Point* points = mesh.property(mesh.points_pph()).data_vector().data();
  Normal* normals = mesh.property(mesh.vertex_normals_pph()).data_vector().data();
  if (offset == glm::dvec3(0.0)) {
    for (size_t k = 0; k < deformation.moved.size(); ++k)
      points[deformation.moved[k]] = deformation.rest[k];
    for (size_t k = 0; k < deformation.shaded.size(); ++k)
      normals[deformation.shaded[k]] = deformation.rest_normals[k];
    return;
  }

  // Over runs of consecutive vertices, so that each loop runs over contiguous arrays.
  const glm::vec3 a(offset);
  const bool mirrored = deformation.mirror.has_value();
  const glm::vec3 r =
      mirrored ? glm::vec3(deformation.mirror->reflect_direction(offset)) : glm::vec3(0.0f);
  const glm::vec3 a_cross_r = glm::cross(a, r);
  const float* rest = floats(deformation.rest);
  const float* weight = deformation.weight.data();
  const float* mirror_weight = deformation.mirror_weight.data();
  size_t k = 0;
  for (const Deformation::Run& run : deformation.moved_runs) {
    const size_t count = run.count;
    float* t = points[run.first_vertex].data();
    const float* p = rest + 3 * k;
    const float* w = weight + k;
    if (!mirrored) {
      move_run(count, p, w, a, t);
    } else {
      move_run_mirrored(count, p, w, mirror_weight + k, a, r, t);
    }
    k += count;
  }

  const float* base = floats(deformation.normal_base);
  const float* slope = floats(deformation.normal_slope);
  const float* mirror_slope = floats(deformation.normal_mirror_slope);
  const float* cross = deformation.normal_cross.data();
  k = 0;
  for (const Deformation::Run& run : deformation.shaded_runs) {
    const size_t count = run.count;
    float* out = normals[run.first_vertex].data();
    if (!mirrored) {
      shade_run(count, base + 3 * k, slope + 3 * k, a, out);
    } else {
      for (size_t j = 0; j < count; ++j) {
        const size_t i = k + j;
        const glm::vec3 n = load(base + 3 * i) + glm::cross(load(slope + 3 * i), a) +
                            glm::cross(load(mirror_slope + 3 * i), r) + cross[i] * a_cross_r;
        store_normalized(n, out + 3 * j);
      }
    }
    k += count;
  }
}

std::vector<uint32_t> default_deformation_region(const Mesh& mesh, const MeshAdjacency& adjacency,
                                                 uint32_t apex) {
  const auto* points = mesh.points();
  glm::dvec3 low(std::numeric_limits<double>::max());
  glm::dvec3 high(std::numeric_limits<double>::lowest());
  for (size_t v = 0; v < mesh.n_vertices(); ++v) {
    const glm::dvec3 p(points[v][0], points[v][1], points[v][2]);
    low = glm::min(low, p);
    high = glm::max(high, p);
  }
  const double reach = kDefaultRegionFraction * glm::length(high - low);
  auto at = [&](uint32_t v) { return glm::dvec3(points[v][0], points[v][1], points[v][2]); };
  // Dijkstra from the apex, stopped at the reach.
  std::vector<double> distance(mesh.n_vertices(), std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, uint32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  std::vector<uint32_t> region;
  distance[apex] = 0.0;
  queue.emplace(0.0, apex);
  while (!queue.empty()) {
    const auto [d, v] = queue.top();
    queue.pop();
    if (d > distance[v]) continue;
    region.push_back(v);
    for (uint32_t k = adjacency.neighbour_offsets[v]; k < adjacency.neighbour_offsets[v + 1]; ++k) {
      const uint32_t n = adjacency.neighbours[k];
      const double through = d + glm::length(at(n) - at(v));
      if (through <= reach && through < distance[n]) {
        distance[n] = through;
        queue.emplace(through, n);
      }
    }
  }
  std::sort(region.begin(), region.end());
  return region;
}

}  // namespace ballmouse::sculpt
