// The session as a whole: commands and their argument errors, device buttons and keys, files
// relative to the log, and undo memory that follows the edits rather than the mesh.
#include "host/sculpt/session.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>

#include "host/sculpt/deformation.h"
#include "host/sculpt/session_commands.h"
#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

using testing::apply_line;
using testing::apply_lines;

void expect_failure(Session& session, const std::string& line, const std::string& message) {
  const ApplyResult result = apply_line(session, line);
  EXPECT_EQ(result.kind, ApplyResult::Kind::failed) << line;
  EXPECT_EQ(result.message, message) << line;
}

TEST(SessionCommands, BadCommandsSayWhichArgumentIsWrong) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":3})"});
  expect_failure(session, R"({"ev":"cmd","name":"wobble"})", "unknown command \"wobble\"");
  expect_failure(session, R"({"ev":"cmd","name":"primitive","shape":"torus"})",
                 "cmd primitive: \"shape\" must be uvsphere, icosphere, cylinder, cube or grid "
                 "(not \"torus\")");
  expect_failure(session, R"({"ev":"cmd","name":"primitive","shape":"icosphere","level":12})",
                 "cmd primitive: \"level\" must be an integer from 0 to 9");
  expect_failure(session, R"({"ev":"cmd","name":"primitive","shape":"cube","rings":3})",
                 "cmd primitive: unknown argument \"rings\"");
  expect_failure(session, R"({"ev":"cmd","name":"falloff","falloff":"gaussian"})",
                 "cmd falloff: unknown falloff \"gaussian\" (bell, cusp, single, box, sine, wave, "
                 "alps, smooth, sphere, root, inverse-square, sharp, linear, constant)");
  expect_failure(session, R"({"ev":"cmd","name":"tool","tool":"chisel"})",
                 "cmd tool: \"tool\" must be one of navigate, create, select, deform, pivot (not "
                 "\"chisel\")");
  expect_failure(session, R"({"ev":"cmd","name":"select","vertices":[1,99]})",
                 "cmd select: \"vertices\": there is no vertex 99 (the mesh has 16)");
  expect_failure(session, R"({"ev":"cmd","name":"select","vertices":[1],"mode":"xor"})",
                 "cmd select: \"mode\" must be set, add or remove (not \"xor\")");
  expect_failure(session, R"({"ev":"cmd","name":"deform","apex":3})",
                 "cmd deform: missing argument \"offset\"");
  expect_failure(session, R"({"ev":"cmd","name":"deform","apex":3,"offset":[0,1]})",
                 "cmd deform: \"offset\" must be three finite numbers [x, y, z]");
  expect_failure(session, R"({"ev":"cmd","name":"pivot","point":"middle"})",
                 "cmd pivot: \"point\" must be three finite numbers [x, y, z]");
  expect_failure(session, R"({"ev":"cmd","name":"load"})", "cmd load: missing argument \"path\"");
  // Nothing of that touched the document.
  EXPECT_EQ(session.history().undo_count(), 0u);
  EXPECT_EQ(session.tool(), Tool::navigate);
}

TEST(SessionCommands, TheTableGivesTheErrorTextsAndTheListing) {
  Session session;
  // A choice's refusal lists the spec's choices, in the spec's order.
  expect_failure(session, R"({"ev":"cmd","name":"element","element":"corner"})",
                 "cmd element: \"element\" must be vertex, edge or face (not \"corner\")");
  expect_failure(session, R"({"ev":"cmd","name":"sweep","radius":0.1})",
                 "cmd sweep: \"radius\" must be a number from 0.500000 to 1000.000000");
  expect_failure(session, R"({"ev":"cmd","name":"commit","now":true})",
                 "cmd commit: unknown argument \"now\"");

  const nlohmann::json listing = session_command_listing();
  ASSERT_EQ(listing.size(), session_commands().size());
  std::set<std::string> names;
  for (const nlohmann::json& command : listing)
    names.insert(command.at("name").get<std::string>());
  EXPECT_EQ(names.size(), listing.size()) << "a command is listed twice";
  const auto primitive = std::find_if(listing.begin(), listing.end(), [](const auto& command) {
    return command.at("name") == "primitive";
  });
  ASSERT_NE(primitive, listing.end());
  const nlohmann::json& shape = primitive->at("arguments").at(0);
  EXPECT_EQ(shape.at("name"), "shape");
  EXPECT_TRUE(shape.at("required").get<bool>());
  EXPECT_EQ(shape.at("choices"),
            nlohmann::json({"uvsphere", "icosphere", "cylinder", "cube", "grid"}));
  const nlohmann::json& level = primitive->at("arguments").at(3);
  EXPECT_EQ(level.at("name"), "level");
  EXPECT_EQ(level.at("min"), 0);
  EXPECT_EQ(level.at("max"), 9);
}

TEST(SessionCommands, SettingsCommands) {
  Session session;
  apply_lines(
      session,
      {R"({"ev":"cmd","name":"tool","tool":"pivot"})",
       R"({"ev":"cmd","name":"falloff","falloff":"inverse-square"})",
       R"({"ev":"cmd","name":"element","element":"edge"})",
       R"({"ev":"cmd","name":"sweep","mode":"toggle","visibility":"see-through","radius":30})",
       R"({"ev":"cmd","name":"mirror","axis":"y","offset":0.5})",
       R"({"ev":"cmd","name":"navigation","translation-lock":true,"dominant-axis":true,"rotation-gain":0.001})",
       R"({"ev":"cmd","name":"projection","kind":"orthographic","half-height":2})"});
  EXPECT_EQ(session.tool(), Tool::pivot);
  EXPECT_EQ(session.falloff(), Falloff::inverse_square);
  EXPECT_EQ(session.element(), Element::edge);
  EXPECT_EQ(session.sweep_settings().mode, SweepMode::toggle);
  EXPECT_FALSE(session.sweep_settings().visible_only);
  EXPECT_EQ(session.sweep_settings().radius, 30.0);
  ASSERT_TRUE(session.mirror());
  EXPECT_EQ(session.mirror()->normal, glm::dvec3(0, 1, 0));
  EXPECT_EQ(session.mirror()->offset, 0.5);
  EXPECT_TRUE(session.motion_settings().translation_locked);
  EXPECT_TRUE(session.motion_settings().dominant_axis);
  EXPECT_FALSE(session.motion_settings().rotation_locked);
  EXPECT_EQ(session.motion_settings().rotation_gain, 0.001);
  EXPECT_EQ(session.chain().projection.kind, ProjectionKind::orthographic);
  EXPECT_EQ(session.chain().projection.half_height, 2.0);
  apply_lines(session, {R"({"ev":"cmd","name":"mirror","axis":"none"})"});
  EXPECT_FALSE(session.mirror());
}

TEST(SessionCommands, ViewSetsHowTheViewIsDrawn) {
  Session session;
  EXPECT_EQ(session.view().stereo, StereoMode::off);
  apply_lines(
      session,
      {R"({"ev":"cmd","name":"view","stereo":"side-by-side","eye-separation":0.1})",
       R"({"ev":"cmd","name":"view","shading":"flat","lighting":"matcap","wireframe":true})",
       R"({"ev":"cmd","name":"view","selection":false,"deformation":false,"pivot":false})"});
  const ViewSettings& view = session.view();
  EXPECT_EQ(view.stereo, StereoMode::side_by_side);
  EXPECT_EQ(view.eye_separation, 0.1);
  EXPECT_EQ(view.shading, Shading::flat);
  EXPECT_EQ(view.lighting, Lighting::matcap);
  EXPECT_TRUE(view.wireframe);
  EXPECT_FALSE(view.show_selection);
  EXPECT_FALSE(view.show_deformation);
  EXPECT_FALSE(view.show_pivot);
  apply_lines(session, {R"({"ev":"cmd","name":"view","stereo":"anaglyph"})"});
  EXPECT_EQ(session.view().stereo, StereoMode::anaglyph);
  EXPECT_EQ(session.view().shading, Shading::flat);  // what a command leaves out stays
}

TEST(SessionCommands, ViewRejectsBadArguments) {
  for (const char* line : {R"({"ev":"cmd","name":"view","stereo":"3d"})",
                           R"({"ev":"cmd","name":"view","eye-separation":-1})",
                           R"({"ev":"cmd","name":"view","wireframe":"yes"})",
                           R"({"ev":"cmd","name":"view","colour":"red"})"}) {
    Session session;
    EXPECT_EQ(apply_line(session, line).kind, ApplyResult::Kind::failed) << line;
    EXPECT_EQ(session.view().stereo, StereoMode::off);
  }
}

TEST(SessionInput, DeviceButtonsToggleOnPressAndCanBeRebound) {
  Session session;
  const ApplyResult first = apply_line(session, R"({"ev":"buttons","mask":1})");
  EXPECT_TRUE(session.motion_settings().dominant_axis);
  EXPECT_EQ(first.notices, std::vector<std::string>{"dominant axis on"});
  apply_lines(session, {R"({"ev":"buttons","mask":1})", R"({"ev":"buttons","mask":0})"});
  EXPECT_TRUE(session.motion_settings().dominant_axis);  // held, then released: no new press
  apply_lines(session, {R"({"ev":"buttons","mask":6})"});
  EXPECT_TRUE(session.motion_settings().translation_locked);
  EXPECT_TRUE(session.motion_settings().rotation_locked);
  apply_lines(session,
              {R"({"ev":"cmd","name":"bind-button","button":4,"action":"reset-view"})",
               R"({"ev":"cmd","name":"navigation","translation-lock":false,"rotation-lock":false})",
               R"({"ev":"motion","axes":[300,0,0,0,500,0]})"});
  EXPECT_NE(session.chain().node, glm::dmat4(1.0));
  apply_lines(session, {R"({"ev":"buttons","mask":8})"});
  EXPECT_EQ(session.chain().node, glm::dmat4(1.0));
}

TEST(SessionInput, ABindingNamesAnyButtonTheDeviceReports) {
  Session session;
  // An Enterprise key number, past the 32 of a serial mask.
  apply_lines(session,
              {R"({"ev":"cmd","name":"bind-button","button":175,"action":"translation-lock"})"});
  EXPECT_EQ(session.button_actions()[174], ButtonAction::translation_lock);
  apply_lines(session, {R"({"ev":"buttons","mask":0,"pressed":[175]})"});
  EXPECT_TRUE(session.motion_settings().translation_locked);
  apply_lines(session, {R"({"ev":"buttons","mask":0})", R"({"ev":"buttons","pressed":[40]})"});
  EXPECT_TRUE(session.motion_settings().translation_locked) << "an unbound button does nothing";
  EXPECT_EQ(
      apply_line(session, R"({"ev":"cmd","name":"bind-button","button":257,"action":"undo"})").kind,
      ApplyResult::Kind::failed);
}

TEST(SessionInput, KeysUndoRedoCommitAndCancel) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})",
                        R"({"ev":"cmd","name":"deform","apex":4,"offset":[0,0,1]})",
                        R"({"ev":"key","key":"enter"})"});
  EXPECT_EQ(session.deformation(), nullptr);
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(4))[2], 1.0f);
  apply_lines(session, {R"({"ev":"key","key":"z","mods":["ctrl"]})"});
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(4))[2], 0.0f);
  apply_lines(session, {R"({"ev":"key","key":"z","mods":["ctrl","shift"]})"});
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(4))[2], 1.0f);
  apply_lines(session, {R"({"ev":"cmd","name":"deform","apex":0,"offset":[0,0,2]})",
                        R"({"ev":"key","key":"escape"})"});
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(0))[2], 0.0f);
  const ApplyResult nothing = apply_line(session, R"({"ev":"key","key":"y","mods":["ctrl"]})");
  EXPECT_EQ(nothing.notices, std::vector<std::string>{"nothing to redo"});
  // Keys without a binding do nothing.
  EXPECT_EQ(apply_line(session, R"({"ev":"key","key":"q"})").kind, ApplyResult::Kind::done);
}

TEST(SessionDeformation, WithNothingSelectedTheRegionAroundTheApexFollows) {
  Session session;
  // 21 x 21 vertices; 220 is the centre.
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":20})",
                        R"({"ev":"cmd","name":"deform","apex":220,"offset":[0,0,1]})"});
  const Mesh& mesh = session.mesh();
  auto at = [&](uint32_t v) {
    const Point& p = mesh.point(mesh.vertex_handle(static_cast<int>(v)));
    return glm::dvec3(p[0], p[1], p[2]);
  };
  glm::dvec3 low(1e30);
  glm::dvec3 high(-1e30);
  for (uint32_t v = 0; v < mesh.n_vertices(); ++v) {
    low = glm::min(low, glm::dvec3(at(v).x, at(v).y, 0.0));
    high = glm::max(high, glm::dvec3(at(v).x, at(v).y, 0.0));
  }
  const double reach = kDefaultRegionFraction * glm::length(high - low);
  EXPECT_DOUBLE_EQ(at(220).z, 1.0);
  size_t partly = 0;
  for (uint32_t v = 0; v < mesh.n_vertices(); ++v) {
    const double z = at(v).z;
    const double from_apex = glm::length(glm::dvec2(at(v)) - glm::dvec2(at(220)));
    // Nothing beyond the reach moves; near the apex the surface follows by f(r).
    if (from_apex > reach) {
      EXPECT_EQ(z, 0.0) << v;
    }
    if (v != 220 && z > 0.0 && z < 1.0) ++partly;
  }
  EXPECT_GE(partly, 4u);
  ASSERT_NE(session.deformation(), nullptr);
  EXPECT_GT(session.deformation()->moved.size(), 5u);

  // A selection of the apex alone is what moves: a spike.
  apply_lines(session, {R"({"ev":"cmd","name":"cancel"})",
                        R"({"ev":"cmd","name":"select","vertices":[220]})",
                        R"({"ev":"cmd","name":"deform","apex":220,"offset":[0,0,1]})"});
  ASSERT_NE(session.deformation(), nullptr);
  EXPECT_EQ(session.deformation()->moved, std::vector<uint32_t>{220});
}

TEST(SessionHistory, EachStepHasATitleAUserReads) {
  Session session;
  apply_lines(session,
              {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":4})",
               R"({"ev":"cmd","name":"select-all"})", R"({"ev":"cmd","name":"select-none"})",
               R"({"ev":"cmd","name":"select-invert"})",
               R"({"ev":"cmd","name":"select","vertices":[12],"mode":"set"})",
               R"({"ev":"cmd","name":"select-grow"})", R"({"ev":"cmd","name":"select-shrink"})",
               R"({"ev":"cmd","name":"deform","apex":12,"offset":[0,0,1]})",
               R"({"ev":"cmd","name":"commit"})"});
  std::vector<std::string> titles;
  for (const UndoStep& step : session.history().undo_steps())
    titles.emplace_back(step_title(step.label));
  EXPECT_EQ(titles,
            (std::vector<std::string>{"Select all", "Select none", "Invert selection", "Select",
                                      "Grow selection", "Shrink selection", "Deform"}));
  EXPECT_EQ(step_title("not a step"), "not a step");
  const ApplyResult undo = apply_line(session, R"({"ev":"cmd","name":"undo"})");
  EXPECT_EQ(undo.notices, std::vector<std::string>{"undid Deform"});
}

TEST(SessionInput, RedoWhileDeformingIsRefused) {
  Session session;
  apply_lines(session,
              {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})",
               R"({"ev":"cmd","name":"select","vertices":[1]})", R"({"ev":"cmd","name":"undo"})",
               R"({"ev":"cmd","name":"deform","apex":4,"offset":[0,0,1]})"});
  const ApplyResult redo = apply_line(session, R"({"ev":"cmd","name":"redo"})");
  EXPECT_EQ(redo.kind, ApplyResult::Kind::refused);
  EXPECT_EQ(redo.message, "commit or cancel the deformation before redoing");
}

TEST(SessionFiles, PathsAreRelativeToTheLogAndErrorsNameTheFile) {
  const testing::TempDir dir;
  testing::write_file(dir / "start.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  Session session(dir.path());
  apply_lines(session, {R"({"ev":"cmd","name":"load","path":"start.off"})",
                        R"({"ev":"cmd","name":"deform","apex":2,"offset":[0,0,0.5]})",
                        R"({"ev":"cmd","name":"save","path":"out.obj"})"});
  EXPECT_EQ(session.deformation(), nullptr);  // saving committed it
  EXPECT_EQ(testing::read_file(dir / "out.obj"),
            "# ballmouse-sculpt\nv 0 0 0\nv 1 0 0\nv 0 1 0.5\nf 1 2 3\n");
  expect_failure(
      session, R"({"ev":"cmd","name":"load","path":"gone.ply"})",
      "cmd load: cannot read '" + (dir / "gone.ply").string() + "': No such file or directory");
  EXPECT_EQ(session.mesh().n_vertices(), 3u);  // the document is still there
  const ApplyResult partly = [&] {
    testing::write_file(dir / "partly.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 2\n");
    return apply_line(session, R"({"ev":"cmd","name":"load","path":"partly.obj"})");
  }();
  EXPECT_EQ(partly.kind, ApplyResult::Kind::done);
  ASSERT_EQ(partly.notices.size(), 1u);
  EXPECT_NE(partly.notices[0].find("skipped 1 of 2 faces: 1 repeat a vertex"), std::string::npos);
}

TEST(SessionHistory, UndoMemoryFollowsWhatChangedNotTheMesh) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"icosphere","level":7})"});
  ASSERT_EQ(session.mesh().n_vertices(), 163842u);
  apply_lines(session,
              {R"({"ev":"cmd","name":"select","vertices":[0,12,13,14,15,16,17,18,19,20]})"});
  const size_t after_select = session.history().bytes();
  EXPECT_LT(after_select, 200u);
  apply_lines(session, {R"({"ev":"cmd","name":"deform","apex":0,"offset":[0,0.2,0]})",
                        R"({"ev":"cmd","name":"commit"})"});
  EXPECT_LT(session.history().bytes() - after_select, 10 * 28u + 200u);
  apply_lines(session, {R"({"ev":"cmd","name":"undo"})", R"({"ev":"cmd","name":"undo"})"});
  EXPECT_EQ(session.history().redo_count(), 2u);
  // A new action forgets what could be redone, and its memory.
  apply_lines(session, {R"({"ev":"cmd","name":"select","vertices":[5]})"});
  EXPECT_EQ(session.history().redo_count(), 0u);
  EXPECT_LT(session.history().bytes(), 200u);
}

TEST(PivotTool, DraggingMovesTheCentreAndNotTheObjectAndAClickCentresOnThePickedPoint) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"icosphere","level":2})",
                        R"({"ev":"motion","axes":[200,-100,0,300,-500,100]})",
                        R"({"ev":"cmd","name":"tool","tool":"pivot"})"});
  auto window_positions = [&] {
    std::vector<glm::dvec2> positions;
    const glm::dmat4 model_to_clip = session.chain().model_to_clip();
    for (const auto v : session.mesh().vertices()) {
      const Point& p = session.mesh().point(v);
      positions.push_back(
          project_to_window(model_to_clip, session.chain().viewport, {p[0], p[1], p[2]}).position);
    }
    return positions;
  };
  const std::vector<glm::dvec2> before = window_positions();
  const glm::dvec3 centre_before(session.chain().node[3]);
  apply_lines(session,
              {R"({"ev":"mouse","x":700,"y":300})", R"({"ev":"press","button":"left"})",
               R"({"ev":"mouse","x":760,"y":330})", R"({"ev":"release","button":"left"})"});
  EXPECT_GT(glm::length(glm::dvec3(session.chain().node[3]) - centre_before), 0.01);
  const std::vector<glm::dvec2> after = window_positions();
  for (size_t i = 0; i < before.size(); ++i)
    EXPECT_NEAR(glm::length(after[i] - before[i]), 0.0, 1e-7);

  // A click without a drag: the centre moves onto the surface under the cursor.
  apply_lines(session, {R"({"ev":"mouse","x":640,"y":360})", R"({"ev":"press","button":"left"})",
                        R"({"ev":"release","button":"left"})"});
  const Ray ray = cursor_ray(session.chain(), {640, 360});
  const glm::dvec3 centre_model = glm::dvec3(
      glm::inverse(session.chain().node * session.chain().model) * session.chain().node[3]);
  const glm::dvec3 along = centre_model - ray.origin;
  EXPECT_NEAR(glm::length(glm::cross(along, ray.direction)) / glm::length(ray.direction), 0.0,
              1e-9);
  EXPECT_NEAR(glm::length(centre_model), 1.0, 0.05);  // on the sphere's surface
  const std::vector<glm::dvec2> centred = window_positions();
  for (size_t i = 0; i < before.size(); ++i)
    EXPECT_NEAR(glm::length(centred[i] - before[i]), 0.0, 1e-7);
  // Clicking beside the object is refused.
  apply_lines(session, {R"({"ev":"mouse","x":5,"y":5})"});
  EXPECT_EQ(apply_line(session, R"({"ev":"press","button":"left"})").kind, ApplyResult::Kind::done);
  const ApplyResult missed = apply_line(session, R"({"ev":"release","button":"left"})");
  EXPECT_EQ(missed.kind, ApplyResult::Kind::refused);
  EXPECT_EQ(missed.message, "nothing under the cursor to centre the rotation on");
}

// A save cannot lose the mesh by accident: an empty document is never written, and a mesh
// loses vertices or faces only through a command that removes them.
TEST(SessionSave, NeverWritesAnEmptyMeshAndShrinksOnlyThroughACommand) {
  const testing::TempDir dir;
  Session session;
  EXPECT_NE(session.save_refusal().find("the mesh is empty"), std::string::npos);
  const ApplyResult empty = session.save(dir / "empty.ply", {});
  EXPECT_EQ(empty.kind, ApplyResult::Kind::failed);
  EXPECT_EQ(empty.message.rfind("not saving '" + (dir / "empty.ply").string() + "': ", 0), 0u)
      << empty.message;
  expect_failure(session,
                 R"({"ev":"cmd","name":"save","path":")" + (dir / "empty.obj").string() + R"("})",
                 "cmd save: not saving '" + (dir / "empty.obj").string() +
                     "': the mesh is empty; no program could open the file again");
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.ply"));
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.obj"));

  const std::filesystem::path octahedron =
      std::filesystem::path(BALLMOUSE_SCULPT_TEST_DATA) / "octahedron.obj";
  ASSERT_EQ(session.apply(load_file_event(octahedron)).kind, ApplyResult::Kind::done);
  EXPECT_EQ(session.save_refusal(), "");
  EXPECT_EQ(session.save(dir / "same.ply", {}).kind, ApplyResult::Kind::done);
  // A delete is a command that removes: the smaller mesh may be saved, and after its undo too.
  apply_lines(session, {R"({"ev":"cmd","name":"select","vertices":[4]})",
                        R"({"ev":"cmd","name":"delete"})"});
  EXPECT_LT(session.mesh().n_vertices(), 6u);
  EXPECT_EQ(session.save_refusal(), "");
  EXPECT_EQ(session.save(dir / "smaller.ply", {}).kind, ApplyResult::Kind::done);
  apply_lines(session, {R"({"ev":"cmd","name":"undo"})"});
  EXPECT_EQ(session.save_refusal(), "");
}

TEST(SessionSave, AFailedOpenSaysWhatIsWrongWithTheFile) {
  const testing::TempDir dir;
  { std::ofstream{dir / "empty.ply"}; }
  Session session;
  const ApplyResult opened = session.apply(load_file_event(dir / "empty.ply"));
  EXPECT_EQ(opened.kind, ApplyResult::Kind::failed);
  const std::string reason = load_file_failure(opened);
  EXPECT_EQ(reason.find("cmd load"), std::string::npos) << reason;
  EXPECT_NE(reason.find((dir / "empty.ply").string()), std::string::npos) << reason;
  EXPECT_EQ(session.mesh().n_vertices(), 0u);
}

}  // namespace
}  // namespace ballmouse::sculpt
