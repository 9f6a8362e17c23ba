#include "host/sculpt/session.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <utility>

#include "host/sculpt/build_mesh.h"
#include "host/sculpt/carry_selection.h"
#include "host/sculpt/move_pivot.h"
#include "host/sculpt/pick.h"
#include "host/sculpt/pinch.h"
#include "host/sculpt/place_vertex_between_rays.h"
#include "host/sculpt/session_commands.h"
#include "host/sculpt/session_outcome.h"
#include "host/sculpt/swept_elements.h"
#include "host/sculpt/update_normals.h"

namespace ballmouse::sculpt {
namespace {

constexpr double kPickRadius = 8.0;  // pixels: how far from the cursor a lone vertex is found

// One counter for the revisions of every session, so that a view which goes on to draw another
// session (a new or restored document) cannot take that session's state for one it has shown.
uint64_t next_revision() {
  static std::atomic<uint64_t> counter{0};
  return ++counter;
}

std::string degrees(double radians) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", glm::degrees(radians));
  return text;
}

}  // namespace

std::string_view tool_name(Tool tool) {
  switch (tool) {
    case Tool::navigate:
      return "navigate";
    case Tool::create:
      return "create";
    case Tool::select:
      return "select";
    case Tool::deform:
      return "deform";
    case Tool::pivot:
      return "pivot";
  }
  return "navigate";
}

std::optional<Tool> tool_from_name(std::string_view name) {
  for (const Tool tool : {Tool::navigate, Tool::create, Tool::select, Tool::deform, Tool::pivot})
    if (tool_name(tool) == name) return tool;
  return std::nullopt;
}

Session::Session(std::filesystem::path base_directory)
    : chain_(default_transform_chain(Viewport{})), base_directory_(std::move(base_directory)) {
  cursor_ = {chain_.viewport.width / 2.0, chain_.viewport.height / 2.0};
  button_actions_[0] = ButtonAction::dominant_axis;
  button_actions_[1] = ButtonAction::translation_lock;
  button_actions_[2] = ButtonAction::rotation_lock;
  selection_.reset(0, 0, 0);
}

ApplyResult Session::apply(const SessionEvent& event) {
  notices_.clear();
  ApplyResult result;
  try {
    std::visit(
        [&](const auto& input) {
          using T = std::decay_t<decltype(input)>;
          if constexpr (std::is_same_v<T, ViewportEvent>) {
            chain_.viewport = {input.width, input.height};
          } else if constexpr (std::is_same_v<T, MotionEvent>) {
            on_motion(input);
          } else if constexpr (std::is_same_v<T, AdvanceEvent>) {
            on_advance(input);
          } else if constexpr (std::is_same_v<T, ButtonsEvent>) {
            on_buttons(input);
          } else if constexpr (std::is_same_v<T, MouseEvent>) {
            on_mouse(input);
          } else if constexpr (std::is_same_v<T, PressEvent>) {
            on_press(input);
          } else if constexpr (std::is_same_v<T, ReleaseEvent>) {
            on_release(input);
          } else if constexpr (std::is_same_v<T, KeyEvent>) {
            on_key(input);
          } else {
            run_session_command(*this, input);
          }
        },
        event.input);
  } catch (const Refusal& refusal) {
    result.kind = ApplyResult::Kind::refused;
    result.message = refusal.message;
  } catch (const Failure& failure) {
    result.kind = ApplyResult::Kind::failed;
    result.message = failure.message;
  }
  result.notices = std::move(notices_);
  notices_.clear();
  return result;
}

ApplyResult Session::save(const std::filesystem::path& path, const SaveOptions& options) {
  notices_.clear();
  ApplyResult result;
  if (std::string error = write_mesh(resolve(path.string()), options); !error.empty()) {
    result.kind = ApplyResult::Kind::failed;
    result.message = std::move(error);
  }
  result.notices = std::move(notices_);
  notices_.clear();
  return result;
}

// ---------------------------------------------------------------------------------------------
// What the commands do

std::filesystem::path Session::resolve(const std::string& path) const {
  const std::filesystem::path given(path);
  return given.is_relative() ? base_directory_ / given : given;
}

void Session::open_document(Mesh&& mesh, MeshAdjacency&& adjacency,
                            std::vector<std::string> notices) {
  cancel_deformation();
  finish_sweep();
  replace_mesh(std::move(mesh), std::move(adjacency));
  history_.clear();
  first_ray_.reset();
  opened();
  for (std::string& notice : notices)
    notices_.push_back(std::move(notice));
}

std::string Session::write_mesh(const std::filesystem::path& path, const SaveOptions& options) {
  commit_deformation();
  if (std::string refusal = save_refusal(); !refusal.empty())
    return "not saving '" + path.string() + "': " + refusal;
  return save_mesh(mesh_arrays(), path, options, notices_);
}

void Session::choose_tool(Tool tool) {
  finish_sweep();
  if (tool != Tool::deform) commit_deformation();
  pivot_drag_.reset();
  if (tool != Tool::create) first_ray_.reset();
  tool_ = tool;
}

void Session::choose_falloff(Falloff falloff) {
  falloff_ = falloff;
  restart_deformation();
}

void Session::set_mirror(const std::optional<MirrorPlane>& plane) {
  mirror_ = plane;
  restart_deformation();
}

void Session::choose_element(Element element) {
  finish_sweep();
  element_ = element;
}

void Session::set_sweep_settings(const SweepSettings& settings) {
  sweep_settings_ = settings;
}

void Session::set_motion_settings(const MotionSettings& settings) {
  motion_ = settings;
}

void Session::set_projection(const Projection& projection) {
  chain_.projection = projection;
}

void Session::set_view(const ViewSettings& view) {
  view_ = view;
}

void Session::bind_button(int button, ButtonAction action) {
  button_actions_.at(static_cast<size_t>(button - 1)) = action;
}

void Session::commit_and_finish_sweep() {
  commit_deformation();
  finish_sweep();
}

void Session::deform(uint32_t apex, const glm::dvec3& offset) {
  if (!deformation_ || deformation_->apex != apex) begin_deformation_at(apex);
  set_offset(offset);
}

void Session::cancel() {
  cancel_deformation();
  first_ray_.reset();
}

void Session::place_pivot(const glm::dvec3& point) {
  set_pivot(glm::dvec3(chain_.node * chain_.model * glm::dvec4(point, 1.0)), chain_);
}

// ---------------------------------------------------------------------------------------------
// Input events

void Session::on_motion(const MotionEvent& motion) {
  if (!motion.period) {
    apply_motion(motion.axes, motion_, chain_);
    // The object moved under a held sweep: what passed under the still cursor is swept too.
    if (sweep_) sweep_step();
    return;
  }
  // The values held so far acted for the period in all: what the frames did not yet apply.
  move_held(*motion.period - held_applied_);
  held_motion_ = motion.axes;
  held_applied_ = 0.0;
}

void Session::on_advance(const AdvanceEvent& advance) {
  move_held(advance.seconds);
  held_applied_ += advance.seconds;
}

void Session::move_held(double seconds) {
  if (seconds == 0.0 || held_motion_ == std::array<int16_t, 6>{}) return;
  apply_motion_for(held_motion_, seconds, motion_, chain_);
  if (sweep_) sweep_step();
}

void Session::on_buttons(const ButtonsEvent& buttons) {
  const input::ButtonSet pressed = buttons.buttons.without(device_buttons_);
  device_buttons_ = buttons.buttons;
  for (const int number : pressed)
    run_action(button_actions_[static_cast<size_t>(number - 1)]);
}

void Session::run_action(ButtonAction action) {
  switch (action) {
    case ButtonAction::none:
      return;
    case ButtonAction::dominant_axis:
      motion_.dominant_axis = !motion_.dominant_axis;
      notices_.push_back(std::string("dominant axis ") + (motion_.dominant_axis ? "on" : "off"));
      return;
    case ButtonAction::translation_lock:
      motion_.translation_locked = !motion_.translation_locked;
      notices_.push_back(std::string("translation ") +
                         (motion_.translation_locked ? "locked" : "unlocked"));
      return;
    case ButtonAction::rotation_lock:
      motion_.rotation_locked = !motion_.rotation_locked;
      notices_.push_back(std::string("rotation ") +
                         (motion_.rotation_locked ? "locked" : "unlocked"));
      return;
    case ButtonAction::reset_view: {
      const Viewport viewport = chain_.viewport;
      const Projection projection = chain_.projection;
      chain_ = default_transform_chain(viewport);
      chain_.projection = projection;
      return;
    }
    case ButtonAction::commit:
      commit_deformation();
      return;
    case ButtonAction::undo:
      undo();
      return;
    case ButtonAction::redo:
      redo();
      return;
  }
}

void Session::on_mouse(const MouseEvent& mouse) {
  const glm::dvec2 position(mouse.x, mouse.y);
  const glm::dvec2 delta = position - cursor_;
  cursor_ = position;
  if (sweep_) sweep_step();
  if (pinching_ && deformation_)
    set_offset(pinch_apex(chain_, deformation_->apex_rest + deformation_->offset, delta) -
               deformation_->apex_rest);
  if (pivot_drag_ && delta != glm::dvec2(0.0)) {
    move_pivot(delta, chain_);
    pivot_drag_->moved = true;
  }
}

void Session::on_press(const PressEvent& press) {
  pressed_[static_cast<size_t>(press.button)] = true;
  const bool left = press.button == MouseButton::left;
  const bool right = press.button == MouseButton::right;
  switch (tool_) {
    case Tool::navigate:
      return;
    case Tool::select:
      if (!left && !right) return;
      commit_deformation();
      finish_sweep();
      {
        const Element element = element_;
        Sweep sweep{right ? SweepMode::remove : sweep_settings_.mode,
                    element,
                    view_frame(chain_),
                    cursor_,
                    {},
                    {}};
        sweep.touched.assign(selection_.of(element).size(), 0);
        sweep_ = std::move(sweep);
      }
      sweep_step();
      return;
    case Tool::deform:
      if (right) {
        cancel_deformation();
        return;
      }
      if (!left) return;
      if (!deformation_) {
        const Pick picked = pick(mesh_, adjacency_, index(), chain_, cursor_, kPickRadius);
        if (!picked.vertex) throw Refusal{"no vertex under the cursor to deform"};
        begin_deformation_at(*picked.vertex);
      }
      pinching_ = true;
      return;
    case Tool::pivot:
      if (left) pivot_drag_ = PivotDrag{};
      return;
    case Tool::create:
      if (right) {
        first_ray_.reset();
        return;
      }
      if (left) create_vertex_click();
      return;
  }
}

void Session::on_release(const ReleaseEvent& release) {
  pressed_[static_cast<size_t>(release.button)] = false;
  if (release.button == MouseButton::middle) return;
  finish_sweep();
  if (release.button != MouseButton::left) return;
  pinching_ = false;
  if (!pivot_drag_) return;
  const bool moved = pivot_drag_->moved;
  pivot_drag_.reset();
  if (moved) return;
  // A click without a drag: centre on the picked point.
  const Pick picked = pick(mesh_, adjacency_, index(), chain_, cursor_, kPickRadius);
  if (!picked.face) throw Refusal{"nothing under the cursor to centre the rotation on"};
  set_pivot(glm::dvec3(chain_.node * chain_.model * glm::dvec4(picked.point, 1.0)), chain_);
}

void Session::on_key(const KeyEvent& key) {
  const bool ctrl = (key.modifiers & kCtrl) != 0;
  const bool shift = (key.modifiers & kShift) != 0;
  if (ctrl && key.key == "z" && !shift) {
    undo();
  } else if (ctrl && ((key.key == "z" && shift) || key.key == "y")) {
    redo();
  } else if (key.key == "enter") {
    commit_deformation();
  } else if (key.key == "escape") {
    cancel();
  } else if (key.key == "delete") {
    run_session_command(*this, CommandEvent{"delete", nlohmann::json::object()});
  } else if (ctrl && key.key == "a") {
    run_session_command(*this, CommandEvent{"select-all", nlohmann::json::object()});
  }
}

// ---------------------------------------------------------------------------------------------
// The document

void Session::new_document(const MeshArrays& arrays) {
  cancel_deformation();
  finish_sweep();
  Mesh mesh;
  const BuildReport report = build_mesh(arrays, mesh);
  if (report.skipped() > 0) notices_.push_back(report.describe(arrays.face_count()));
  MeshAdjacency adjacency;
  build_adjacency(mesh, adjacency);
  update_normals(adjacency, mesh);
  replace_mesh(std::move(mesh), std::move(adjacency));
  history_.clear();
  first_ray_.reset();
  opened();
}

void Session::opened() {
  opened_vertices_ = mesh_.n_vertices();
  opened_faces_ = mesh_.n_faces();
  removed_by_command_ = false;
}

std::string Session::save_refusal() const {
  const size_t vertices = mesh_.n_vertices();
  const size_t faces = mesh_.n_faces();
  if (vertices == 0) return "the mesh is empty; no program could open the file again";
  if (removed_by_command_ || (vertices >= opened_vertices_ && faces >= opened_faces_)) return {};
  return "the mesh has " + std::to_string(vertices) + " vertices and " + std::to_string(faces) +
         " faces, fewer than the " + std::to_string(opened_vertices_) + " and " +
         std::to_string(opened_faces_) + " it was opened with, and no command removed any";
}

void Session::replace_mesh(Mesh&& mesh, MeshAdjacency&& adjacency) {
  mesh_ = std::move(mesh);
  adjacency_ = std::move(adjacency);
  selection_.reset(mesh_.n_vertices(), mesh_.n_edges(), mesh_.n_faces());
  build_spatial_index(mesh_, adjacency_, index_);
  index_stale_ = false;
  revisions_.topology = next_revision();
  revisions_.geometry = next_revision();
  revisions_.selection = next_revision();
  deformation_span_.reset();
}

const SpatialIndex& Session::index() {
  if (index_stale_) refit_spatial_index(mesh_, index_);
  index_stale_ = false;
  return index_;
}

void Session::record(UndoStep step) {
  if (!step.changes.empty()) history_.record(std::move(step));
}

void Session::undo() {
  finish_sweep();
  if (deformation_) {
    cancel_deformation();
    notices_.push_back("cancelled the deformation");
    return;
  }
  if (!history_.can_undo()) {
    notices_.push_back("nothing to undo");
    return;
  }
  UndoStep step = history_.take_undo();
  for (auto change = step.changes.rbegin(); change != step.changes.rend(); ++change)
    revert(*change);
  notices_.push_back("undid " + std::string(step_title(step.label)));
  history_.undone(std::move(step));
}

void Session::redo() {
  finish_sweep();
  if (deformation_) throw Refusal{"commit or cancel the deformation before redoing"};
  if (!history_.can_redo()) {
    notices_.push_back("nothing to redo");
    return;
  }
  UndoStep step = history_.take_redo();
  for (Change& change : step.changes)
    reapply(change);
  notices_.push_back("redid " + std::string(step_title(step.label)));
  history_.redone(std::move(step));
}

void Session::revert(Change& change) {
  if (const auto* geometry = std::get_if<GeometryChange>(&change)) {
    apply_geometry(*geometry, false);
  } else if (const auto* selection = std::get_if<SelectionChange>(&change)) {
    flip_selection(*selection);
  } else if (auto* topology = std::get_if<TopologyChange>(&change)) {
    apply_topology(*topology, false);
  }
}

void Session::reapply(Change& change) {
  if (const auto* geometry = std::get_if<GeometryChange>(&change)) {
    apply_geometry(*geometry, true);
  } else if (const auto* selection = std::get_if<SelectionChange>(&change)) {
    flip_selection(*selection);
  } else if (auto* topology = std::get_if<TopologyChange>(&change)) {
    apply_topology(*topology, true);
  }
}

void Session::apply_geometry(const GeometryChange& change, bool forward) {
  Point* points = mesh_.property(mesh_.points_pph()).data_vector().data();
  const std::vector<Point>& positions = forward ? change.after : change.before;
  for (size_t k = 0; k < change.vertices.size(); ++k)
    points[change.vertices[k]] = positions[k];
  update_normals(adjacency_, change.vertices, mesh_);
  index_stale_ = true;
  geometry_changed();
}

void Session::flip_selection(const SelectionChange& change) {
  std::vector<uint8_t>& flags = selection_.of(change.element);
  for (const uint32_t i : change.flipped)
    flags[i] = flags[i] != 0 ? 0 : 1;
  if (!change.flipped.empty()) revisions_.selection = next_revision();
}

std::string Session::apply_topology(TopologyChange& change, bool forward) {
  const MeshDiff diff = forward ? change.diff : change.diff.inverse();
  MeshArrays after;
  if (std::string error = apply_mesh_diff(mesh_arrays(), diff, after); !error.empty()) return error;
  Mesh mesh;
  const BuildReport report = build_mesh(after, mesh);
  if (report.skipped() > 0) return "the result would not be a valid mesh: " + report.first_problem;
  // A vertex where two fans of faces meet only at that vertex (a bowtie) is not a manifold
  // surface either, though the halfedge mesh can hold it.
  // Undo restores a state that was accepted before, whatever it held.
  for (const uint32_t v : forward ? diff.inserted_faces.vertices : std::vector<uint32_t>{})
    if (!mesh.is_manifold(mesh.vertex_handle(static_cast<int>(v))))
      return "the result would not be a valid mesh: vertex " + std::to_string(v) +
             " would join faces that share only that vertex";

  MeshAdjacency adjacency;
  build_adjacency(mesh, adjacency);
  update_normals(adjacency, mesh);

  Selection carried;
  if (forward) {
    change.lost = {};
    carry_selection(selection_, mesh_, diff, mesh, nullptr, carried, &change.lost);
  } else {
    carry_selection(selection_, mesh_, diff, mesh, &change.lost, carried, nullptr);
  }
  if (mesh.n_vertices() < mesh_.n_vertices() || mesh.n_faces() < mesh_.n_faces())
    removed_by_command_ = true;
  replace_mesh(std::move(mesh), std::move(adjacency));
  selection_ = std::move(carried);
  return {};
}

void Session::edit_topology(const std::string& label, MeshDiff diff) {
  commit_deformation();
  finish_sweep();
  TopologyChange change{std::move(diff), {}};
  if (std::string error = apply_topology(change, true); !error.empty())
    throw Refusal{label + ": " + error};
  UndoStep step{label, {}};
  step.changes.emplace_back(std::move(change));
  record(std::move(step));
}

void Session::change_selection(const std::string& label, std::vector<SelectionChange> changes) {
  UndoStep step{label, {}};
  for (SelectionChange& change : changes) {
    if (change.flipped.empty()) continue;
    flip_selection(change);
    step.changes.emplace_back(std::move(change));
  }
  record(std::move(step));
}

// ---------------------------------------------------------------------------------------------
// Deformation

std::vector<uint32_t> Session::deformation_vertices() const {
  std::vector<uint8_t> flags = selection_.vertices;
  for (uint32_t e = 0; e < selection_.edges.size(); ++e) {
    if (selection_.edges[e] == 0) continue;
    const auto halfedge = mesh_.halfedge_handle(mesh_.edge_handle(static_cast<int>(e)), 0);
    flags[mesh_.from_vertex_handle(halfedge).idx()] = 1;
    flags[mesh_.to_vertex_handle(halfedge).idx()] = 1;
  }
  for (uint32_t f = 0; f < selection_.faces.size(); ++f) {
    if (selection_.faces[f] == 0) continue;
    for (uint32_t k = adjacency_.face_offsets[f]; k < adjacency_.face_offsets[f + 1]; ++k)
      flags[adjacency_.face_vertices[k]] = 1;
  }
  return selected_indices(flags);
}

std::vector<uint32_t> Session::deformation_region(uint32_t apex) const {
  std::vector<uint32_t> vertices = deformation_vertices();
  // Nothing was selected but the apex, which the deformation joined to the selection.
  const bool only_joined_apex = vertices.size() == 1 && !deformation_selection_.empty();
  if (only_joined_apex) return default_deformation_region(mesh_, adjacency_, apex);
  return vertices;
}

void Session::begin_deformation_at(uint32_t apex) {
  commit_deformation();
  finish_sweep();
  deformation_selection_.clear();
  if (selection_.vertices[apex] == 0) {
    SelectionChange joins{Element::vertex, {apex}};
    flip_selection(joins);
    deformation_selection_.push_back(std::move(joins));
  }
  deformation_ = begin_deformation(mesh_, adjacency_, index(), deformation_region(apex), apex,
                                   falloff_, mirror_);
  deformation_began();
  if (deformation_->unmatched_mirror_vertices > 0)
    notices_.push_back("mirror: " + std::to_string(deformation_->unmatched_mirror_vertices) +
                       " selected vertices have no mirror image");
}

void Session::restart_deformation() {
  if (!deformation_) return;
  const glm::dvec3 offset = deformation_->offset;
  const uint32_t apex = deformation_->apex;
  set_deformation_offset(glm::dvec3(0.0), *deformation_, mesh_);
  geometry_changed();
  deformation_ = begin_deformation(mesh_, adjacency_, index(), deformation_region(apex), apex,
                                   falloff_, mirror_);
  deformation_began();
  set_offset(offset);
}

void Session::set_offset(const glm::dvec3& offset) {
  set_deformation_offset(offset, *deformation_, mesh_);
  geometry_changed();
}

void Session::commit_deformation() {
  pinching_ = false;
  if (!deformation_) return;
  UndoStep step{"deform", {}};
  for (SelectionChange& change : deformation_selection_)
    step.changes.emplace_back(std::move(change));
  deformation_selection_.clear();
  if (deformation_->offset != glm::dvec3(0.0)) {
    // The deformation ends here: its arrays become the undo record instead of being copied.
    GeometryChange geometry;
    geometry.vertices = std::move(deformation_->moved);
    geometry.before = std::move(deformation_->rest);
    geometry.after.reserve(geometry.vertices.size());
    const Point* points = mesh_.points();
    for (const uint32_t v : geometry.vertices)
      geometry.after.push_back(points[v]);
    // normal_region(moved) is the shaded set: the span still holds every change made.
    update_normals(adjacency_, geometry.vertices, mesh_);
    index_stale_ = true;
    geometry_changed();
    step.changes.emplace_back(std::move(geometry));
  }
  deformation_.reset();
  revisions_.deformation = next_revision();
  record(std::move(step));
}

void Session::geometry_changed() {
  revisions_.geometry = next_revision();
  if (deformation_ && deformation_span_) deformation_span_->last_revision = revisions_.geometry;
}

void Session::deformation_began() {
  revisions_.deformation = next_revision();
  deformation_span_ = DeformationSpan{revisions_.geometry, revisions_.geometry,
                                      deformation_->moved_runs, deformation_->shaded_runs};
}

void Session::cancel_deformation() {
  pinching_ = false;
  if (!deformation_) return;
  set_deformation_offset(glm::dvec3(0.0), *deformation_, mesh_);
  geometry_changed();
  for (const SelectionChange& change : deformation_selection_)
    flip_selection(change);
  deformation_selection_.clear();
  deformation_.reset();
  revisions_.deformation = next_revision();
}

// ---------------------------------------------------------------------------------------------
// Tools

bool Session::element_visible(Element element, uint32_t i, const ViewFrame& frame) {
  switch (element) {
    case Element::vertex:
      return vertex_visible(mesh_, adjacency_, index(), frame, i);
    case Element::edge:
      return edge_visible(mesh_, adjacency_, index(), frame, i);
    case Element::face:
      return face_visible(mesh_, adjacency_, index(), frame, i);
  }
  return false;
}

void Session::sweep_step() {
  Sweep& sweep = *sweep_;
  const ViewFrame now = view_frame(chain_);
  std::vector<uint32_t> swept;
  swept_elements(mesh_, adjacency_, index(), {&sweep.last_frame, sweep.last_cursor},
                 {&now, cursor_}, sweep_settings_.radius, sweep.element, swept);
  std::vector<uint8_t>& flags = selection_.of(sweep.element);
  bool flipped = false;
  for (const uint32_t i : swept) {
    if (sweep.touched[i] != 0) continue;
    const uint8_t wanted = sweep.mode == SweepMode::add      ? 1
                           : sweep.mode == SweepMode::remove ? 0
                                                             : (flags[i] != 0 ? 0 : 1);
    if (flags[i] == wanted) continue;
    if (sweep_settings_.visible_only && !element_visible(sweep.element, i, now)) continue;
    sweep.touched[i] = 1;
    flags[i] = wanted;
    sweep.flipped.push_back(i);
    flipped = true;
  }
  if (flipped) revisions_.selection = next_revision();
  sweep.last_frame = now;
  sweep.last_cursor = cursor_;
}

void Session::finish_sweep() {
  if (!sweep_) return;
  SelectionChange change{sweep_->element, std::move(sweep_->flipped)};
  sweep_.reset();
  std::sort(change.flipped.begin(), change.flipped.end());
  if (change.flipped.empty()) return;
  UndoStep step{"sweep selection", {}};
  step.changes.emplace_back(std::move(change));
  record(std::move(step));
}

void Session::create_vertex_click() {
  const Ray ray = cursor_ray(chain_, cursor_);
  if (!first_ray_) {
    first_ray_ = ray;
    notices_.push_back("first ray set: turn the object and click on the same place again");
    return;
  }
  const RayPairPlacement placement = place_vertex_between_rays(*first_ray_, ray);
  if (!placement.placed)
    throw Refusal{"the two rays are only " + degrees(placement.angle) +
                  " degrees apart: turn the object further before the second click"};
  first_ray_.reset();
  MeshDiff diff;
  const auto vertex = static_cast<uint32_t>(mesh_.n_vertices());
  diff.inserted_vertices.push_back(vertex);
  diff.inserted_positions.emplace_back(static_cast<float>(placement.point.x),
                                       static_cast<float>(placement.point.y),
                                       static_cast<float>(placement.point.z));
  edit_topology("create vertex", std::move(diff));
  char gap[32];
  std::snprintf(gap, sizeof gap, "%.3g", placement.gap);
  notices_.push_back("vertex " + std::to_string(vertex) + " placed: the rays are " +
                     degrees(placement.angle) + " degrees apart and pass " + gap +
                     " apart at their closest");
  if (placement.s < 0.0 || placement.t < 0.0)
    notices_.push_back("the new vertex lies behind the eye of one of the two views");
}

SessionEvent load_file_event(const std::filesystem::path& path) {
  return {std::nullopt, CommandEvent{"load", {{"path", std::filesystem::absolute(path).string()}}}};
}

std::string load_file_failure(const ApplyResult& result) {
  constexpr std::string_view kPrefix = "cmd load: ";
  const std::string_view message = result.message;
  return std::string(message.starts_with(kPrefix) ? message.substr(kPrefix.size()) : message);
}

}  // namespace ballmouse::sculpt
