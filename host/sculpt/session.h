// The document and everything that acts on it: the mesh, the selection, the transformation
// chain, the active tool and deformation, and the undo history. Every input, from the GUI or
// from a log, arrives through apply() as a session event (session_event.h), so a replayed log
// takes exactly the code path the live session took.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "host/sculpt/adjacency.h"
#include "host/sculpt/apply_motion.h"
#include "host/sculpt/cursor_ray.h"
#include "host/sculpt/deformation.h"
#include "host/sculpt/falloff.h"
#include "host/sculpt/history.h"
#include "host/sculpt/mesh.h"
#include "host/sculpt/mirror_plane.h"
#include "host/sculpt/save_mesh.h"
#include "host/sculpt/selection.h"
#include "host/sculpt/session_event.h"
#include "host/sculpt/spatial_index.h"
#include "host/sculpt/transform_chain.h"
#include "host/sculpt/view_settings.h"
#include "host/sculpt/visibility.h"

namespace ballmouse::sculpt {

enum class Tool { navigate, create, select, deform, pivot };

enum class SweepMode { add, remove, toggle };

struct SweepSettings {
  SweepMode mode = SweepMode::add;
  bool visible_only = true;  // false: see-through, the back of the object is selected too
  double radius = 12.0;      // cursor disc, pixels
};

// What a device button does when pressed (cmd bind-button).
enum class ButtonAction {
  none,
  dominant_axis,
  translation_lock,
  rotation_lock,
  reset_view,
  commit,
  undo,
  redo,
};

struct ApplyResult {
  enum class Kind {
    done,
    refused,  // a valid request the document cannot carry out now; nothing changed
    failed,   // the event itself is wrong (bad arguments, unreadable file); a replay stops
  };
  Kind kind = Kind::done;
  std::string message;               // why, when refused or failed
  std::vector<std::string> notices;  // for the user: what was skipped, placement quality, ...
};

class Session {
 public:
  // Relative paths in load and save commands are resolved against base_directory (a replayed
  // log's own directory, so that a log and its meshes travel together).
  explicit Session(std::filesystem::path base_directory = {});

  ApplyResult apply(const SessionEvent& event);

  // Writes the mesh (format from the extension), committing a running deformation first.
  // Refused as a failure, the file untouched, when save_refusal() says why.
  ApplyResult save(const std::filesystem::path& path, const SaveOptions& options);

  /// Why writing the mesh now would lose work by accident, or empty: it has no vertex (no
  /// program could open the file again), or fewer vertices or faces than the mesh the document
  /// was opened or made with (load, primitive) while no command since removed any.
  std::string save_refusal() const;

  const Mesh& mesh() const { return mesh_; }
  const MeshAdjacency& adjacency() const { return adjacency_; }
  MeshArrays mesh_arrays() const { return to_mesh_arrays(mesh_, adjacency_); }
  const Selection& selection() const { return selection_; }
  // Whether the mouse button is held: pressed and not yet released.
  bool pressed(MouseButton button) const { return pressed_[static_cast<size_t>(button)]; }
  Element element() const { return element_; }
  const TransformChain& chain() const { return chain_; }
  Tool tool() const { return tool_; }
  Falloff falloff() const { return falloff_; }
  const std::optional<MirrorPlane>& mirror() const { return mirror_; }
  const MotionSettings& motion_settings() const { return motion_; }
  // The device's values held as velocities (the last motion event with a period): the main loop
  // advances them at each frame while they are not all zero.
  const std::array<int16_t, 6>& held_motion() const { return held_motion_; }
  // Seconds of the held values that advance events applied since their motion event.
  double held_seconds_applied() const { return held_applied_; }
  const SweepSettings& sweep_settings() const { return sweep_settings_; }
  const ViewSettings& view() const { return view_; }
  const Deformation* deformation() const { return deformation_ ? &*deformation_ : nullptr; }
  // Create tool: the reference line of the first click, drawn fixed in the model.
  const std::optional<Ray>& first_ray() const { return first_ray_; }
  const History& history() const { return history_; }
  // Device button n (1..256, input::ButtonSet) is button_actions()[n - 1].
  const std::array<ButtonAction, input::ButtonSet::kMaxButton>& button_actions() const {
    return button_actions_;
  }
  const glm::dvec2& cursor() const { return cursor_; }

  // Change tracking for views that mirror the document (the renderer's GPU buffers): whenever
  // a part of the document changes, its counter takes a value larger than any revision any
  // session had before.
  struct Revisions {
    uint64_t topology = 0;     // the mesh was replaced: new elements or connectivity
    uint64_t geometry = 0;     // positions or normals changed
    uint64_t selection = 0;    // selection flags changed
    uint64_t deformation = 0;  // a deformation began or ended
  };
  // The vertices one deformation changed: between the geometry revision it began from and the
  // one it ended at (or the current one while it runs), only the positions of its moved and
  // the normals of its shaded vertices changed, so a copy of the mesh taken at any revision in
  // between is brought up to date by those ranges alone.
  struct DeformationSpan {
    uint64_t first_revision = 0;
    uint64_t last_revision = 0;  // while it runs: the current geometry revision
    std::vector<Deformation::Run> moved_runs;
    std::vector<Deformation::Run> shaded_runs;
  };
  const Revisions& revisions() const { return revisions_; }
  // The running deformation's span, or the span of the last deformation that ended.
  const std::optional<DeformationSpan>& deformation_span() const { return deformation_span_; }

  // What the commands of the session log do (session_commands.cpp), each keeping the
  // document's rules itself: which running deformation is committed or cancelled, which sweep
  // or drag ends, what becomes one undo step.

  // A path of a command, relative to the base directory unless absolute.
  std::filesystem::path resolve(const std::string& path) const;
  // A document made from the arrays (cmd primitive), or read from a file (cmd load, with the
  // file's notices): empty history, the mesh later saves are checked against.
  void new_document(const MeshArrays& arrays);
  void open_document(Mesh&& mesh, MeshAdjacency&& adjacency, std::vector<std::string> notices);
  // Commits a running deformation and writes the mesh to the resolved path: why not, or empty.
  std::string write_mesh(const std::filesystem::path& path, const SaveOptions& options);
  void choose_tool(Tool tool);
  void choose_falloff(Falloff falloff);
  void set_mirror(const std::optional<MirrorPlane>& plane);
  void choose_element(Element element);
  void set_sweep_settings(const SweepSettings& settings);
  void set_motion_settings(const MotionSettings& settings);
  void set_projection(const Projection& projection);
  void set_view(const ViewSettings& view);
  void bind_button(int button, ButtonAction action);  // button 1..256
  void run_action(ButtonAction action);
  // Before a selection edit: a running deformation committed, a sweep ended.
  void commit_and_finish_sweep();
  // One undo step under the label.
  void change_selection(const std::string& label, std::vector<SelectionChange> changes);
  void edit_topology(const std::string& label, MeshDiff diff);
  // The deformation at the apex, begun (committing any other) if needed, displaced by offset.
  void deform(uint32_t apex, const glm::dvec3& offset);
  void commit_deformation();
  // Drops a running deformation and a first creation ray.
  void cancel();
  void undo();
  void redo();
  // The centre of rotation to a point in model coordinates; nothing moves on screen.
  void place_pivot(const glm::dvec3& point);
  // The vertices of the selection: those selected and the corners of selected edges and faces.
  std::vector<uint32_t> deformation_vertices() const;

 private:
  struct Sweep {
    SweepMode mode;
    Element element;
    ViewFrame last_frame;
    glm::dvec2 last_cursor;
    std::vector<uint8_t> touched;  // elements this sweep already decided
    std::vector<uint32_t> flipped;
  };
  struct PivotDrag {
    bool moved = false;
  };

  // Input events.
  void on_motion(const MotionEvent& motion);
  void on_advance(const AdvanceEvent& advance);
  void move_held(double seconds);
  void on_buttons(const ButtonsEvent& buttons);
  void on_mouse(const MouseEvent& mouse);
  void on_press(const PressEvent& press);
  void on_release(const ReleaseEvent& release);
  void on_key(const KeyEvent& key);

  // The document.
  // The mesh just loaded or made is the one later saves are checked against.
  void opened();
  void replace_mesh(Mesh&& mesh, MeshAdjacency&& adjacency);
  const SpatialIndex& index();
  void record(UndoStep step);
  void revert(Change& change);
  void reapply(Change& change);
  void apply_geometry(const GeometryChange& change, bool forward);
  void flip_selection(const SelectionChange& change);
  // Rebuilds the mesh with the diff applied (forward) or reverted; the refusal if the result
  // would not be a valid mesh, with nothing changed.
  std::string apply_topology(TopologyChange& change, bool forward);

  // Deformation.
  // What a deformation at the apex moves: the selected vertices, or with nothing selected the
  // default region around the apex (default_deformation_region).
  std::vector<uint32_t> deformation_region(uint32_t apex) const;
  void begin_deformation_at(uint32_t apex);
  void restart_deformation();
  void set_offset(const glm::dvec3& offset);
  void cancel_deformation();
  void geometry_changed();
  void deformation_began();

  // Tools.
  void sweep_step();
  void finish_sweep();
  void create_vertex_click();
  bool element_visible(Element element, uint32_t index, const ViewFrame& frame);

  Mesh mesh_;
  MeshAdjacency adjacency_;
  SpatialIndex index_;
  bool index_stale_ = false;
  Selection selection_;
  Element element_ = Element::vertex;
  TransformChain chain_;
  MotionSettings motion_;
  std::array<int16_t, 6> held_motion_{};
  double held_applied_ = 0.0;  // seconds of the held values that advance events applied
  SweepSettings sweep_settings_;
  ViewSettings view_;
  Tool tool_ = Tool::navigate;
  Falloff falloff_ = Falloff::bell;
  std::optional<MirrorPlane> mirror_;
  std::array<ButtonAction, input::ButtonSet::kMaxButton> button_actions_{};
  input::ButtonSet device_buttons_;
  History history_;
  std::filesystem::path base_directory_;
  size_t opened_vertices_ = 0;  // of the mesh the document was opened or made with
  size_t opened_faces_ = 0;
  bool removed_by_command_ = false;  // a topology change since left fewer vertices or faces

  glm::dvec2 cursor_;
  std::array<bool, 3> pressed_{};  // by MouseButton
  std::optional<Sweep> sweep_;
  std::optional<Deformation> deformation_;
  std::vector<SelectionChange> deformation_selection_;  // the apex joining the selection
  bool pinching_ = false;
  std::optional<PivotDrag> pivot_drag_;
  std::optional<Ray> first_ray_;

  std::vector<std::string> notices_;  // collected during one apply()

  Revisions revisions_;
  std::optional<DeformationSpan> deformation_span_;
};

/// The "load" command for a mesh file a user names (--open, the Open dialog): its absolute
/// path, so that the document's base folder does not matter.
SessionEvent load_file_event(const std::filesystem::path& path);
/// Why a load_file_event failed, for the user who named the file (without the "cmd load: " a
/// log's reader needs).
std::string load_file_failure(const ApplyResult& result);

std::string_view tool_name(Tool tool);
std::optional<Tool> tool_from_name(std::string_view name);

}  // namespace ballmouse::sculpt
