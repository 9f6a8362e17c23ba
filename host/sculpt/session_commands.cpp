#include "host/sculpt/session_commands.h"

#include <algorithm>
#include <array>
#include <limits>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "host/sculpt/cube.h"
#include "host/sculpt/cylinder.h"
#include "host/sculpt/delete_elements.h"
#include "host/sculpt/fill_holes.h"
#include "host/sculpt/icosphere.h"
#include "host/sculpt/load_mesh.h"
#include "host/sculpt/merge_vertices.h"
#include "host/sculpt/plane_grid.h"
#include "host/sculpt/polygonize.h"
#include "host/sculpt/session_outcome.h"
#include "host/sculpt/split_edges.h"
#include "host/sculpt/split_face.h"
#include "host/sculpt/uv_sphere.h"

namespace ballmouse::sculpt {
namespace {

template <typename T>
using Meaning = std::pair<std::string_view, T>;

const Meaning<SweepMode> kSweepModes[] = {
    {"add", SweepMode::add}, {"remove", SweepMode::remove}, {"toggle", SweepMode::toggle}};
const Meaning<bool> kVisibleOnly[] = {{"visible-only", true}, {"see-through", false}};
const Meaning<ProjectionKind> kProjectionKinds[] = {{"perspective", ProjectionKind::perspective},
                                                    {"orthographic", ProjectionKind::orthographic}};
const Meaning<StereoMode> kStereoModes[] = {{"off", StereoMode::off},
                                            {"anaglyph", StereoMode::anaglyph},
                                            {"side-by-side", StereoMode::side_by_side}};
const Meaning<Shading> kShadings[] = {{"smooth", Shading::smooth}, {"flat", Shading::flat}};
const Meaning<Lighting> kLightings[] = {{"headlight", Lighting::headlight},
                                        {"matcap", Lighting::matcap}};
const Meaning<ButtonAction> kButtonActions[] = {
    {"none", ButtonAction::none},
    {"dominant-axis", ButtonAction::dominant_axis},
    {"translation-lock", ButtonAction::translation_lock},
    {"rotation-lock", ButtonAction::rotation_lock},
    {"reset-view", ButtonAction::reset_view},
    {"commit", ButtonAction::commit},
    {"undo", ButtonAction::undo},
    {"redo", ButtonAction::redo}};
// The plane's normal; "none", no plane, is the zero vector.
const Meaning<glm::dvec3> kMirrorAxes[] = {{"x", {1.0, 0.0, 0.0}},
                                           {"y", {0.0, 1.0, 0.0}},
                                           {"z", {0.0, 0.0, 1.0}},
                                           {"none", {0.0, 0.0, 0.0}}};

template <typename T, size_t N>
std::vector<std::string> spellings(const Meaning<T> (&meanings)[N]) {
  std::vector<std::string> names;
  for (const auto& [spelling, meaning] : meanings)
    names.emplace_back(spelling);
  return names;
}

template <typename T, size_t N, typename Name>
std::vector<std::string> spellings(const std::array<T, N>& values, Name name) {
  std::vector<std::string> names;
  for (const T value : values)
    names.emplace_back(name(value));
  return names;
}

const std::vector<std::string> kShapes = {"uvsphere", "icosphere", "cylinder", "cube", "grid"};
const std::vector<std::string> kToolNames = spellings(
    std::array{Tool::navigate, Tool::create, Tool::select, Tool::deform, Tool::pivot}, tool_name);
const std::vector<std::string> kElementNames =
    spellings(std::array{Element::vertex, Element::edge, Element::face}, element_name);

// The rows of the argument specs.
ArgumentSpec of_kind(std::string_view name, ArgumentKind kind, bool required = false) {
  ArgumentSpec spec;
  spec.name = name;
  spec.kind = kind;
  spec.required = required;
  return spec;
}
ArgumentSpec integer_in(std::string_view name, int64_t lo, int64_t hi, bool required = false) {
  ArgumentSpec spec = of_kind(name, ArgumentKind::integer, required);
  spec.lo = static_cast<double>(lo);
  spec.hi = static_cast<double>(hi);
  return spec;
}
ArgumentSpec number_in(std::string_view name, double lo, double hi) {
  ArgumentSpec spec = of_kind(name, ArgumentKind::number);
  spec.lo = lo;
  spec.hi = hi;
  return spec;
}
ArgumentSpec choice_of(std::string_view name, std::vector<std::string> choices,
                       bool required = false, ChoiceWording wording = ChoiceWording::one_of) {
  ArgumentSpec spec = of_kind(name, ArgumentKind::choice, required);
  spec.choices = std::move(choices);
  spec.wording = wording;
  return spec;
}
constexpr bool kRequired = true;
constexpr bool kOptional = false;
ArgumentSpec element_spec(bool required = kOptional) {
  return choice_of("element", kElementNames, required, ChoiceWording::listed);
}

// The flips that turn flags into exactly `wanted` (set), or add or remove them.
SelectionChange selection_change(Element element, const std::vector<uint8_t>& flags,
                                 const std::vector<uint32_t>& indices, const std::string& mode) {
  SelectionChange change{element, {}};
  std::vector<uint8_t> wanted = flags;
  if (mode == "set") std::fill(wanted.begin(), wanted.end(), 0);
  for (const uint32_t i : indices)
    wanted[i] = mode == "remove" ? 0 : 1;
  for (uint32_t i = 0; i < flags.size(); ++i)
    if ((flags[i] != 0) != (wanted[i] != 0)) change.flipped.push_back(i);
  return change;
}

SelectionChange flips_to(Element element, const std::vector<uint8_t>& flags,
                         const std::vector<uint8_t>& wanted) {
  SelectionChange change{element, {}};
  for (uint32_t i = 0; i < flags.size(); ++i)
    if ((flags[i] != 0) != (wanted[i] != 0)) change.flipped.push_back(i);
  return change;
}

// ---------------------------------------------------------------------------------------------
// Document

void primitive(Session& session, Arguments& args) {
  const std::string shape = args.choice("shape");
  MeshArrays arrays;
  if (shape == "uvsphere") {
    uv_sphere(static_cast<int>(args.integer_or("rings", 2, 2048, 16)),
              static_cast<int>(args.integer_or("segments", 3, 4096, 32)), arrays);
  } else if (shape == "icosphere") {
    if (args.has("frequency"))
      icosphere(static_cast<int>(args.integer("frequency")), arrays);
    else
      icosphere(1 << args.integer_or("level", 3), arrays);
  } else if (shape == "cylinder") {
    cylinder(static_cast<int>(args.integer_or("segments", 3, 4096, 32)),
             static_cast<int>(args.integer_or("rings", 1, 2048, 1)), arrays);
  } else if (shape == "cube") {
    cube(static_cast<int>(args.integer_or("segments", 1, 1024, 1)), arrays);
  } else {
    plane_grid(static_cast<int>(args.integer_or("segments", 1, 2048, 10)), arrays);
  }
  args.done();
  session.new_document(arrays);
}

void load(Session& session, Arguments& args) {
  const std::filesystem::path path = session.resolve(args.text("path"));
  args.done();
  Mesh loaded;
  MeshAdjacency adjacency;
  LoadResult result = load_mesh(path, loaded, adjacency);
  if (!result.ok()) throw Failure{"cmd load: " + result.error};
  session.open_document(std::move(loaded), std::move(adjacency), std::move(result.notices));
}

void save(Session& session, Arguments& args) {
  const std::filesystem::path path = session.resolve(args.text("path"));
  SaveOptions options;
  options.binary = args.boolean_or("binary", true);
  args.done();
  if (std::string error = session.write_mesh(path, options); !error.empty())
    throw Failure{"cmd save: " + error};
}

// ---------------------------------------------------------------------------------------------
// Tools and settings

void tool(Session& session, Arguments& args) {
  const auto chosen = tool_from_name(args.choice("tool"));
  args.done();
  session.choose_tool(*chosen);
}

void falloff(Session& session, Arguments& args) {
  const auto chosen = falloff_from_name(args.choice("falloff"));
  args.done();
  session.choose_falloff(*chosen);
}

void mirror(Session& session, Arguments& args) {
  std::optional<MirrorPlane> plane;
  if (args.has("normal")) {
    const glm::dvec3 normal = args.point("normal");
    if (glm::length(normal) == 0.0) args.fail("\"normal\" must not be zero");
    plane = MirrorPlane{glm::normalize(normal), args.number_or("offset", 0.0)};
  } else {
    const glm::dvec3 normal = args.choice<glm::dvec3>("axis", kMirrorAxes);
    const double offset = args.number_or("offset", 0.0);
    if (normal != glm::dvec3(0.0)) plane = MirrorPlane{normal, offset};
  }
  args.done();
  session.set_mirror(plane);
}

void element(Session& session, Arguments& args) {
  const auto chosen = element_from_name(args.choice("element"));
  args.done();
  session.choose_element(*chosen);
}

void sweep(Session& session, Arguments& args) {
  SweepSettings settings = session.sweep_settings();
  if (args.has("mode")) settings.mode = args.choice<SweepMode>("mode", kSweepModes);
  if (args.has("visibility")) settings.visible_only = args.choice<bool>("visibility", kVisibleOnly);
  settings.radius = args.number_or("radius", settings.radius);
  args.done();
  session.set_sweep_settings(settings);
}

void navigation(Session& session, Arguments& args) {
  MotionSettings motion = session.motion_settings();
  motion.translation_gain = args.number_or("translation-gain", motion.translation_gain);
  motion.rotation_gain = args.number_or("rotation-gain", motion.rotation_gain);
  motion.translation_locked = args.boolean_or("translation-lock", motion.translation_locked);
  motion.rotation_locked = args.boolean_or("rotation-lock", motion.rotation_locked);
  motion.dominant_axis = args.boolean_or("dominant-axis", motion.dominant_axis);
  args.done();
  session.set_motion_settings(motion);
}

void projection(Session& session, Arguments& args) {
  Projection projection = session.chain().projection;
  if (args.has("kind")) projection.kind = args.choice<ProjectionKind>("kind", kProjectionKinds);
  projection.vertical_fov =
      glm::radians(args.number_or("fov", glm::degrees(projection.vertical_fov)));
  projection.half_height = args.number_or("half-height", projection.half_height);
  args.done();
  session.set_projection(projection);
}

void view(Session& session, Arguments& args) {
  ViewSettings view = session.view();
  if (args.has("stereo")) view.stereo = args.choice<StereoMode>("stereo", kStereoModes);
  view.eye_separation = args.number_or("eye-separation", view.eye_separation);
  if (args.has("shading")) view.shading = args.choice<Shading>("shading", kShadings);
  if (args.has("lighting")) view.lighting = args.choice<Lighting>("lighting", kLightings);
  view.wireframe = args.boolean_or("wireframe", view.wireframe);
  view.show_selection = args.boolean_or("selection", view.show_selection);
  view.show_deformation = args.boolean_or("deformation", view.show_deformation);
  view.show_pivot = args.boolean_or("pivot", view.show_pivot);
  args.done();
  session.set_view(view);
}

void reset_view(Session& session, Arguments& args) {
  args.done();
  session.run_action(ButtonAction::reset_view);
}

void bind_button(Session& session, Arguments& args) {
  const auto button = static_cast<int>(args.integer("button"));
  const ButtonAction action = args.choice<ButtonAction>("action", kButtonActions);
  args.done();
  session.bind_button(button, action);
}

// ---------------------------------------------------------------------------------------------
// Selection

void select_listed(Session& session, Arguments& args) {
  const Mesh& mesh = session.mesh();
  const Selection& selection = session.selection();
  const std::string mode = args.choice_or("mode", "set");
  std::vector<SelectionChange> changes;
  if (args.has("vertices"))
    changes.push_back(selection_change(Element::vertex, selection.vertices,
                                       args.indices("vertices", mesh.n_vertices()), mode));
  if (args.has("faces"))
    changes.push_back(selection_change(Element::face, selection.faces,
                                       args.indices("faces", mesh.n_faces()), mode));
  if (args.has("edges")) {
    std::vector<uint32_t> edges;
    for (const auto& [a, b] : args.vertex_pairs("edges", mesh.n_vertices())) {
      const auto halfedge = mesh.find_halfedge(mesh.vertex_handle(static_cast<int>(a)),
                                               mesh.vertex_handle(static_cast<int>(b)));
      if (!halfedge.is_valid())
        args.fail("vertices " + std::to_string(a) + " and " + std::to_string(b) +
                  " are not joined by an edge");
      edges.push_back(static_cast<uint32_t>(mesh.edge_handle(halfedge).idx()));
    }
    changes.push_back(selection_change(Element::edge, selection.edges, edges, mode));
  }
  if (changes.empty()) args.fail("give \"vertices\", \"edges\" or \"faces\"");
  args.done();
  session.commit_and_finish_sweep();
  session.change_selection("select", std::move(changes));
}

// The "element" argument, or the session's element when it is left out.
Element element_or_current(Session& session, Arguments& args) {
  const Element element =
      args.has("element") ? *element_from_name(args.choice("element")) : session.element();
  return element;
}

// Every flag of the element set to the result of `wanted` on its current value.
template <typename Wanted>
void select_each(Session& session, Arguments& args, const std::string& label, Wanted wanted) {
  const Element element = element_or_current(session, args);
  args.done();
  session.commit_and_finish_sweep();
  const std::vector<uint8_t>& flags = session.selection().of(element);
  std::vector<uint8_t> result(flags.size());
  std::transform(flags.begin(), flags.end(), result.begin(), wanted);
  session.change_selection(label, {flips_to(element, flags, result)});
}

void select_all(Session& session, Arguments& args) {
  select_each(session, args, "select-all", [](uint8_t) -> uint8_t { return 1; });
}

void select_none(Session& session, Arguments& args) {
  select_each(session, args, "select-none", [](uint8_t) -> uint8_t { return 0; });
}

void select_invert(Session& session, Arguments& args) {
  select_each(session, args, "select-invert",
              [](uint8_t flag) -> uint8_t { return flag != 0 ? 0 : 1; });
}

// Growing: a selected element selects its neighbours (vertices joined by an edge; edges and
// faces sharing a vertex). Shrinking: a selected element with an unselected neighbour is
// dropped. `rings` times.
void grow_or_shrink(Session& session, Arguments& args, const std::string& label, bool grow) {
  const Element element = element_or_current(session, args);
  const auto rings = static_cast<int>(args.integer_or("rings", 1));
  args.done();
  session.commit_and_finish_sweep();
  const Mesh& mesh = session.mesh();
  const MeshAdjacency& adjacency = session.adjacency();
  const std::vector<uint8_t>& flags = session.selection().of(element);
  std::vector<uint8_t> wanted = flags;
  auto vertices_of = [&](uint32_t i, std::vector<uint32_t>& out) {
    out.clear();
    if (element == Element::vertex) {
      out.push_back(i);
    } else if (element == Element::face) {
      out.assign(adjacency.face_vertices.begin() + adjacency.face_offsets[i],
                 adjacency.face_vertices.begin() + adjacency.face_offsets[i + 1]);
    } else {
      const auto halfedge = mesh.halfedge_handle(mesh.edge_handle(static_cast<int>(i)), 0);
      out = {static_cast<uint32_t>(mesh.from_vertex_handle(halfedge).idx()),
             static_cast<uint32_t>(mesh.to_vertex_handle(halfedge).idx())};
    }
  };
  auto elements_at = [&](uint32_t v, std::vector<uint32_t>& out) {
    out.clear();
    if (element == Element::vertex) {
      out.assign(adjacency.neighbours.begin() + adjacency.neighbour_offsets[v],
                 adjacency.neighbours.begin() + adjacency.neighbour_offsets[v + 1]);
    } else if (element == Element::face) {
      out.assign(adjacency.vertex_faces.begin() + adjacency.vertex_face_offsets[v],
                 adjacency.vertex_faces.begin() + adjacency.vertex_face_offsets[v + 1]);
    } else {
      for (const auto halfedge : mesh.voh_range(mesh.vertex_handle(static_cast<int>(v))))
        out.push_back(static_cast<uint32_t>(mesh.edge_handle(halfedge).idx()));
    }
  };
  std::vector<uint32_t> corners;
  std::vector<uint32_t> around;
  for (int ring = 0; ring < rings; ++ring) {
    const std::vector<uint8_t> current = wanted;
    for (uint32_t i = 0; i < current.size(); ++i) {
      if (current[i] == 0) continue;
      vertices_of(i, corners);
      for (const uint32_t v : corners) {
        elements_at(v, around);
        for (const uint32_t j : around) {
          if (grow)
            wanted[j] = 1;
          else if (current[j] == 0)
            wanted[i] = 0;
        }
      }
    }
  }
  session.change_selection(label, {flips_to(element, flags, wanted)});
}

void select_grow(Session& session, Arguments& args) {
  grow_or_shrink(session, args, "select-grow", true);
}

void select_shrink(Session& session, Arguments& args) {
  grow_or_shrink(session, args, "select-shrink", false);
}

// ---------------------------------------------------------------------------------------------
// Deformation, pivot and history

void deform(Session& session, Arguments& args) {
  const size_t vertex_count = session.mesh().n_vertices();
  const auto apex = static_cast<uint32_t>(
      args.integer("apex", 0, std::max<int64_t>(0, static_cast<int64_t>(vertex_count) - 1)));
  const glm::dvec3 offset = args.point("offset");
  args.done();
  if (vertex_count == 0) throw Refusal{"cmd deform: the mesh has no vertices"};
  session.deform(apex, offset);
}

// The commands that take no argument and do one thing: commit, cancel, undo, redo.
template <void (Session::*action)()>
void without_arguments(Session& session, Arguments& args) {
  args.done();
  (session.*action)();
}

void pivot(Session& session, Arguments& args) {
  const glm::dvec3 point = args.point("point");
  args.done();
  session.place_pivot(point);
}

// ---------------------------------------------------------------------------------------------
// Topology

std::vector<uint32_t> selected_vertices(const Session& session) {
  return selected_indices(session.selection().vertices);
}

void polygonize_vertices(Session& session, Arguments& args) {
  const std::vector<uint32_t> vertices = args.indices("vertices", session.mesh().n_vertices());
  args.done();
  MeshDiff diff;
  if (std::string error = polygonize(session.adjacency(), vertices, diff); !error.empty())
    throw Refusal{"polygonize: " + error};
  session.commit_deformation();
  // The order the user gave first; the reverse if only that matches the neighbours' winding.
  try {
    session.edit_topology("polygonize", diff);
  } catch (const Refusal& refusal) {
    std::vector<uint32_t> reversed(vertices.rbegin(), vertices.rend());
    polygonize(session.adjacency(), reversed, diff);
    try {
      session.edit_topology("polygonize", diff);
    } catch (const Refusal&) {
      throw refusal;
    }
  }
}

void fill_hole(Session& session, Arguments& args) {
  args.done();
  session.commit_deformation();
  MeshDiff diff;
  std::vector<uint8_t> flags(session.mesh().n_vertices(), 0);
  for (const uint32_t v : session.deformation_vertices())
    flags[v] = 1;
  if (std::string error = fill_holes(session.mesh(), flags, diff); !error.empty())
    throw Refusal{"fill-hole: " + error};
  session.edit_topology("fill hole", std::move(diff));
}

void split_edge(Session& session, Arguments& args) {
  const Mesh& mesh = session.mesh();
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  if (args.has("edges")) {
    edges = args.vertex_pairs("edges", mesh.n_vertices());
  } else {
    for (const uint32_t e : selected_indices(session.selection().edges)) {
      const auto halfedge = mesh.halfedge_handle(mesh.edge_handle(static_cast<int>(e)), 0);
      edges.emplace_back(mesh.from_vertex_handle(halfedge).idx(),
                         mesh.to_vertex_handle(halfedge).idx());
    }
  }
  args.done();
  if (const std::vector<uint32_t> selected = selected_vertices(session);
      edges.empty() && selected.size() == 2)
    edges.emplace_back(selected[0], selected[1]);
  MeshDiff diff;
  if (std::string error = split_edges(mesh, session.adjacency(), edges, diff); !error.empty())
    throw Refusal{"split-edge: " + error};
  session.edit_topology("split edge", std::move(diff));
}

void split_face_between(Session& session, Arguments& args) {
  std::vector<uint32_t> ends = args.has("vertices")
                                   ? args.indices("vertices", session.mesh().n_vertices())
                                   : selected_vertices(session);
  args.done();
  if (ends.size() != 2) throw Refusal{"split-face: select exactly two vertices of one face"};
  MeshDiff diff;
  if (std::string error = split_face(session.adjacency(), ends[0], ends[1], diff); !error.empty())
    throw Refusal{"split-face: " + error};
  session.edit_topology("split face", std::move(diff));
}

void delete_selection(Session& session, Arguments& args) {
  args.done();
  session.commit_deformation();
  MeshDiff diff;
  if (std::string error =
          delete_elements(session.mesh(), session.adjacency(), session.selection(), diff);
      !error.empty())
    throw Refusal{"delete: " + error};
  session.edit_topology("delete", std::move(diff));
}

void merge(Session& session, Arguments& args) {
  const std::vector<uint32_t> vertices = args.has("vertices")
                                             ? args.indices("vertices", session.mesh().n_vertices())
                                             : selected_vertices(session);
  args.done();
  session.commit_deformation();
  MeshDiff diff;
  if (std::string error = merge_vertices(session.mesh(), session.adjacency(), vertices, diff);
      !error.empty())
    throw Refusal{"merge: " + error};
  session.edit_topology("merge", std::move(diff));
}

constexpr ReferenceSection kDocument{"Document", ""};
constexpr ReferenceSection kToolsAndSettings{"Tools and settings", ""};
constexpr ReferenceSection kSelection{
    "Selection",
    "Indices are 0-based, as in the saved file. Each command commits a deformation in progress and "
    "is\none undo step."};
constexpr ReferenceSection kDeformation{"Deformation, pivot and history", ""};
constexpr ReferenceSection kTopology{
    "Topology",
    "Each edit is one undo step and is refused with a message, the mesh unchanged, when the "
    "result\nwould not be a valid manifold mesh."};

}  // namespace

const std::vector<SessionCommand>& session_commands() {
  using enum ArgumentKind;
  static const std::vector<SessionCommand> commands = {
      {"primitive",
       primitive,
       {choice_of("shape", kShapes, kRequired, ChoiceWording::listed), integer_in("rings", 1, 2048),
        integer_in("segments", 1, 4096), integer_in("level", 0, 9),
        integer_in("frequency", 1, 700)},
       {&kDocument,
        "`shape`: `uvsphere` (`rings` 2–2048, default 16; `segments` 3–4096, default 32), "
        "`icosphere` (`level` 0–9, default 3, or `frequency` 1–700), `cylinder` (`segments` "
        "3–4096, default 32; `rings` 1–2048, default 1), `cube` (`segments` 1–1024, default 1), "
        "`grid` (`segments` 1–2048, default 10; a square from −1 to 1 in x and y)",
        "a new document: the shape, empty history"}},
      {"load",
       load,
       {of_kind("path", text, kRequired)},
       {&kDocument, "`path`: a `.obj`, `.off`, `.ply` or `.stl` file",
        "opens the mesh, empty history; problems found in the file are notices"}},
      {"save",
       save,
       {of_kind("path", text, kRequired), of_kind("binary", boolean)},
       {&kDocument,
        "`path`; `binary`: true (default) or false, for PLY, STL and OFF (OBJ is always text)",
        "commits any deformation and writes the mesh atomically; refuses a save that would "
        "silently lose part of the mesh"}},
      {"tool",
       tool,
       {choice_of("tool", kToolNames, kRequired)},
       {&kToolsAndSettings, "`tool`: `navigate`, `create`, `select`, `deform` or `pivot`",
        "what the mouse does (section 1); leaving `deform` commits"}},
      {"falloff",
       falloff,
       {choice_of("falloff", spellings(kFalloffs, falloff_name), kRequired,
                  ChoiceWording::unknown_value)},
       {&kToolsAndSettings, "`falloff`: one of the fourteen names of section 3.1",
        "the decay function; a deformation in progress is recomputed with it"}},
      {"mirror",
       mirror,
       {choice_of("axis", spellings(kMirrorAxes), kOptional, ChoiceWording::listed),
        of_kind("normal", point), number_in("offset", -1e9, 1e9)},
       {&kToolsAndSettings,
        "`axis`: `x`, `y`, `z` or `none`, or `normal`: [x, y, z] not zero; `offset`: −1e9 to 1e9, "
        "default 0",
        "mirror symmetry across the plane normal · p = offset (model coordinates)"}},
      {"element",
       element,
       {element_spec(kRequired)},
       {&kToolsAndSettings, "`element`: `vertex`, `edge` or `face`", "what selection works on"}},
      {"sweep",
       sweep,
       {choice_of("mode", spellings(kSweepModes)), choice_of("visibility", spellings(kVisibleOnly)),
        number_in("radius", 0.5, 1000.0)},
       {&kToolsAndSettings,
        "`mode`: `add`, `remove` or `toggle`; `visibility`: `visible-only` or `see-through`; "
        "`radius`: 0.5–1000 pixels",
        "how a sweep selects"}},
      {"navigation",
       navigation,
       {number_in("translation-gain", 0.0, 1.0), number_in("rotation-gain", 0.0, 1.0),
        of_kind("translation-lock", boolean), of_kind("rotation-lock", boolean),
        of_kind("dominant-axis", boolean)},
       {&kToolsAndSettings,
        "`translation-gain`, `rotation-gain`: 0–1 per count; `translation-lock`, `rotation-lock`, "
        "`dominant-axis`: true or false",
        "how the device moves the object (section 4)"}},
      {"projection",
       projection,
       {choice_of("kind", spellings(kProjectionKinds)), number_in("fov", 1.0, 170.0),
        number_in("half-height", 1e-6, 1e6)},
       {&kToolsAndSettings,
        "`kind`: `perspective` or `orthographic`; `fov`: 1–170 degrees; `half-height`: 1e−6 to 1e6 "
        "eye units",
        "the projection P"}},
      {"view",
       view,
       {choice_of("stereo", spellings(kStereoModes)),
        number_in("eye-separation", 0.0, kMaxEyeSeparation),
        choice_of("shading", spellings(kShadings)), choice_of("lighting", spellings(kLightings)),
        of_kind("wireframe", boolean), of_kind("selection", boolean),
        of_kind("deformation", boolean), of_kind("pivot", boolean)},
       {&kToolsAndSettings,
        "`stereo`: `off`, `anaglyph` or `side-by-side`; `eye-separation`: 0–1 eye units; "
        "`shading`: `smooth` or `flat`; `lighting`: `headlight` or `matcap`; `wireframe`, "
        "`selection`, `deformation`, `pivot`: true or false",
        "how the view is drawn (the overlays: selection, apex and region, pivot cross)"}},
      {"reset-view",
       reset_view,
       {},
       {&kToolsAndSettings, "none", "the object back in front of the camera, projection kept"}},
      {"bind-button",
       bind_button,
       {integer_in("button", 1, input::ButtonSet::kMaxButton, kRequired),
        choice_of("action", spellings(kButtonActions), kRequired)},
       {&kToolsAndSettings,
        "`button`: 1–256; `action`: `none`, `dominant-axis`, `translation-lock`, `rotation-lock`, "
        "`reset-view`, `commit`, `undo` or `redo`",
        "what a device button does"}},
      {"select",
       select_listed,
       {of_kind("vertices", vertices), of_kind("faces", faces), of_kind("edges", vertex_pairs),
        choice_of("mode", {"set", "add", "remove"}, kOptional, ChoiceWording::listed)},
       {&kSelection,
        "`vertices`, `faces`: lists of indices; `edges`: list of [a, b] vertex pairs joined by an "
        "edge; `mode`: `set` (default), `add` or `remove`",
        "at least one list; `set` replaces the selection of the listed kinds"}},
      {"select-all",
       select_all,
       {element_spec()},
       {&kSelection, "`element`: optional, the current element by default",
        "the whole kind selected, cleared or inverted"}},
      {"select-none", select_none, {element_spec()}, {&kSelection, "", ""}},
      {"select-invert", select_invert, {element_spec()}, {&kSelection, "", ""}},
      {"select-grow",
       select_grow,
       {element_spec(), integer_in("rings", 1, 1000)},
       {&kSelection, "`element` as above; `rings`: 1–1000, default 1",
        "adds the neighbours (vertices joined by an edge; edges and faces sharing a vertex), or "
        "drops the elements with an unselected neighbour, `rings` times"}},
      {"select-shrink",
       select_shrink,
       {element_spec(), integer_in("rings", 1, 1000)},
       {&kSelection, "", ""}},
      {"deform",
       deform,
       {integer_in("apex", 0, std::numeric_limits<uint32_t>::max(), kRequired),
        of_kind("offset", point, kRequired)},
       {&kDeformation, "`apex`: a vertex index; `offset`: [x, y, z], model coordinates",
        "sets A of the deformation at that apex (section 1.5), beginning one (and committing any "
        "other) if needed"}},
      {"commit",
       without_arguments<&Session::commit_deformation>,
       {},
       {&kDeformation, "none", "makes the deformation permanent, one undo step"}},
      {"cancel",
       without_arguments<&Session::cancel>,
       {},
       {&kDeformation, "none",
        "A = 0, the deformation dropped; also forgets a first creation ray"}},
      {"pivot",
       pivot,
       {of_kind("point", point, kRequired)},
       {&kDeformation, "`point`: [x, y, z], model coordinates",
        "the centre of rotation moves there, nothing moves on screen (section 1.7)"}},
      {"undo",
       without_arguments<&Session::undo>,
       {},
       {&kDeformation, "none", "one step back or forward; undo during a deformation cancels it"}},
      {"redo", without_arguments<&Session::redo>, {}, {&kDeformation, "", ""}},
      {"polygonize",
       polygonize_vertices,
       {of_kind("vertices", vertices, kRequired)},
       {&kTopology, "`vertices`: a closed loop of indices",
        "a new face through them, in the order given or reversed, whichever matches the "
        "neighbours' winding"}},
      {"fill-hole",
       fill_hole,
       {},
       {&kTopology, "none", "fills the holes whose boundary vertices are selected"}},
      {"split-edge",
       split_edge,
       {of_kind("edges", vertex_pairs)},
       {&kTopology,
        "`edges`: list of [a, b] pairs, optional (else the selected edges, or the two selected "
        "vertices)",
        "a new vertex in the middle of each edge"}},
      {"split-face",
       split_face_between,
       {of_kind("vertices", vertices)},
       {&kTopology,
        "`vertices`: two indices of one face, optional (else the two selected vertices)",
        "the face cut in two between them"}},
      {"delete",
       delete_selection,
       {},
       {&kTopology, "none",
        "deletes the selected faces, the faces on selected edges and around selected vertices, the "
        "selected vertices, and any vertex this leaves without a face"}},
      {"merge",
       merge,
       {of_kind("vertices", vertices)},
       {&kTopology, "`vertices`: indices, optional (else the selected vertices)",
        "the vertices merged into one at their centre"}},
  };
  return commands;
}

void run_session_command(Session& session, const CommandEvent& command) {
  for (const SessionCommand& row : session_commands()) {
    if (row.name != command.name) continue;
    Arguments arguments(command, row.arguments);
    row.run(session, arguments);
    return;
  }
  throw Failure{"unknown command \"" + command.name + "\""};
}

nlohmann::json session_command_listing() {
  nlohmann::json listing = nlohmann::json::array();
  for (const SessionCommand& row : session_commands()) {
    nlohmann::json arguments = nlohmann::json::array();
    for (const ArgumentSpec& spec : row.arguments)
      arguments.push_back(argument_listing(spec));
    listing.push_back({{"name", row.name}, {"arguments", arguments}});
  }
  return listing;
}

std::string session_command_reference() {
  struct Row {
    std::string names;  // "`a`, `b`"
    const CommandReference* reference;
  };
  std::vector<Row> rows;
  for (const SessionCommand& command : session_commands()) {
    const std::string name = "`" + std::string(command.name) + "`";
    if (command.reference.section == nullptr)
      throw std::logic_error("session command " + name + " has no reference section");
    if (command.reference.effect.empty() && !rows.empty() &&
        rows.back().reference->section == command.reference.section) {
      rows.back().names += ", " + name;
    } else {
      rows.push_back({name, &command.reference});
    }
  }
  std::string markdown;
  const ReferenceSection* section = nullptr;
  int number = 0;
  for (const Row& row : rows) {
    if (row.reference->section != section) {
      section = row.reference->section;
      if (number > 0) markdown += '\n';
      markdown +=
          "#### 8.3." + std::to_string(++number) + " " + std::string(section->title) + "\n\n";
      if (!section->intro.empty()) markdown += std::string(section->intro) + "\n\n";
      markdown += "| command | arguments | effect |\n|---|---|---|\n";
    }
    markdown += "| " + row.names + " | " + std::string(row.reference->arguments) + " | " +
                std::string(row.reference->effect) + " |\n";
  }
  return markdown;
}

}  // namespace ballmouse::sculpt
