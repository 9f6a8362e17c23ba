// Topology edits: each keeps the mesh valid or refuses with a clear message and changes
// nothing; undo restores the mesh and the selection bit for bit, redo repeats the edit exactly.
#include <gtest/gtest.h>

#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

using testing::apply_line;
using testing::apply_lines;
using testing::snapshot;

struct State {
  testing::MeshSnapshot mesh;
  Selection selection;
};

State state_of(const Session& session) {
  return {snapshot(session.mesh()), session.selection()};
}

void expect_same(const State& expected, const Session& session) {
  EXPECT_EQ(snapshot(session.mesh()), expected.mesh);
  EXPECT_EQ(session.selection().vertices, expected.selection.vertices);
  EXPECT_EQ(session.selection().edges, expected.selection.edges);
  EXPECT_EQ(session.selection().faces, expected.selection.faces);
}

// Runs the edit; checks validity, then undo and redo bit for bit.
void edit_and_check_undo(Session& session, const std::string& edit) {
  const State before = state_of(session);
  const size_t steps = session.history().undo_count();
  const ApplyResult result = apply_line(session, edit);
  ASSERT_EQ(result.kind, ApplyResult::Kind::done) << edit << ": " << result.message;
  EXPECT_TRUE(testing::mesh_is_valid(session.mesh())) << edit;
  EXPECT_EQ(session.history().undo_count(), steps + 1);
  const State after = state_of(session);
  apply_lines(session, {R"({"ev":"cmd","name":"undo"})"});
  expect_same(before, session);
  apply_lines(session, {R"({"ev":"cmd","name":"redo"})"});
  expect_same(after, session);
}

void expect_refused(Session& session, const std::string& edit, const std::string& message) {
  const State before = state_of(session);
  const size_t steps = session.history().undo_count();
  const ApplyResult result = apply_line(session, edit);
  EXPECT_EQ(result.kind, ApplyResult::Kind::refused) << edit;
  EXPECT_EQ(result.message, message) << edit;
  expect_same(before, session);
  EXPECT_EQ(session.history().undo_count(), steps);
}

std::vector<uint32_t> face_vertices(const Session& session, uint32_t face) {
  std::vector<uint32_t> vertices;
  for (const auto v : session.mesh().fv_range(session.mesh().face_handle(static_cast<int>(face))))
    vertices.push_back(static_cast<uint32_t>(v.idx()));
  return vertices;
}

Session loaded(const testing::TempDir& dir, const std::string& obj) {
  testing::write_file(dir / "start.obj", obj);
  Session session(dir.path());
  apply_lines(session, {R"({"ev":"cmd","name":"load","path":"start.obj"})"});
  return session;
}

TEST(Polygonize, MakesAFaceInEitherGivenOrder) {
  const testing::TempDir dir;
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 0.5 0\nf 1 2 3\n";
  for (const char* order : {"[1,4,2]", "[2,4,1]"}) {
    Session session = loaded(dir, obj);
    edit_and_check_undo(
        session, std::string(R"({"ev":"cmd","name":"polygonize","vertices":)") + order + "}");
    ASSERT_EQ(session.mesh().n_faces(), 2u);
    // The winding follows the neighbour whichever way round the vertices were given.
    EXPECT_EQ(face_vertices(session, 1), (std::vector<uint32_t>{1, 4, 2})) << order;
  }
}

TEST(Polygonize, RefusesWhatWouldBreakTheMesh) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})"});
  expect_refused(session, R"({"ev":"cmd","name":"polygonize","vertices":[1,4,0]})",
                 "polygonize: the result would not be a valid mesh: face 4 (vertices 1 4 0) would "
                 "make the mesh non-manifold (complex edge or vertex)");
  expect_refused(session, R"({"ev":"cmd","name":"polygonize","vertices":[1,4]})",
                 "polygonize: a face needs at least three vertices");
  expect_refused(session, R"({"ev":"cmd","name":"polygonize","vertices":[0,2,0]})",
                 "polygonize: a face cannot use the same vertex twice");
  const ApplyResult out_of_range =
      apply_line(session, R"({"ev":"cmd","name":"polygonize","vertices":[0,2,9]})");
  EXPECT_EQ(out_of_range.kind, ApplyResult::Kind::failed);
  EXPECT_EQ(out_of_range.message,
            "cmd polygonize: \"vertices\": there is no vertex 9 (the mesh has 9)");
}

TEST(FillHole, ClosesABoundaryLoopWithOneFace) {
  Session session;
  apply_lines(session,
              {R"({"ev":"cmd","name":"primitive","shape":"cylinder","segments":8,"rings":1})",
               R"({"ev":"cmd","name":"select","vertices":[16]})"});
  edit_and_check_undo(session, R"({"ev":"cmd","name":"delete"})");  // the top cap
  ASSERT_EQ(session.mesh().n_faces(), 16u);
  expect_refused(session, R"({"ev":"cmd","name":"fill-hole"})",
                 "fill-hole: no hole to fill: select every vertex of a boundary loop");
  apply_lines(session, {R"({"ev":"cmd","name":"select","vertices":[0,1,2,3,4,5,6,7]})"});
  edit_and_check_undo(session, R"({"ev":"cmd","name":"fill-hole"})");
  ASSERT_EQ(session.mesh().n_faces(), 17u);
  EXPECT_EQ(face_vertices(session, 16).size(), 8u);
  for (const auto halfedge : session.mesh().halfedges())
    EXPECT_FALSE(halfedge.is_boundary());
  // The new face faces out, like the cap it replaces.
  EXPECT_GT(session.mesh().normal(session.mesh().face_handle(16))[1], 0.99f);
}

TEST(SplitEdge, PutsAVertexAtTheMidpointIntoBothFaces) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})",
                        R"({"ev":"cmd","name":"select","edges":[[1,4]]})"});
  edit_and_check_undo(session, R"({"ev":"cmd","name":"split-edge"})");
  ASSERT_EQ(session.mesh().n_vertices(), 10u);
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(9)), Point(0.0f, -0.5f, 0.0f));
  EXPECT_EQ(face_vertices(session, 0), (std::vector<uint32_t>{0, 1, 9, 4, 3}));
  EXPECT_EQ(face_vertices(session, 1), (std::vector<uint32_t>{1, 2, 5, 4, 9}));
  // Two selected vertices name the edge too; two that share no edge are refused.
  apply_lines(session, {R"({"ev":"cmd","name":"select-none","element":"edge"})",
                        R"({"ev":"cmd","name":"select","vertices":[6,7]})"});
  edit_and_check_undo(session, R"({"ev":"cmd","name":"split-edge"})");
  apply_lines(session, {R"({"ev":"cmd","name":"select","vertices":[0,8]})"});
  expect_refused(session, R"({"ev":"cmd","name":"split-edge"})",
                 "split-edge: vertices 0 and 8 are not joined by an edge");
}

TEST(SplitFace, CutsAFaceAlongANewEdge) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})"});
  edit_and_check_undo(session, R"({"ev":"cmd","name":"split-face","vertices":[0,4]})");
  ASSERT_EQ(session.mesh().n_faces(), 5u);
  EXPECT_EQ(face_vertices(session, 0), (std::vector<uint32_t>{0, 1, 4}));
  EXPECT_EQ(face_vertices(session, 4), (std::vector<uint32_t>{4, 3, 0}));
  expect_refused(session, R"({"ev":"cmd","name":"split-face","vertices":[1,2]})",
                 "split-face: vertices 1 and 2 are already joined by an edge of face 1");
  expect_refused(session, R"({"ev":"cmd","name":"split-face","vertices":[0,8]})",
                 "split-face: vertices 0 and 8 share no face");
  expect_refused(session, R"({"ev":"cmd","name":"split-face"})",
                 "split-face: select exactly two vertices of one face");
}

TEST(Delete, RemovesFacesVerticesAndWhatIsLeftAlone) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":3})",
                        R"({"ev":"cmd","name":"select","vertices":[5]})"});
  // Vertex 5's four faces go; vertices 0, 1 and 4 are left without a face and go too.
  edit_and_check_undo(session, R"({"ev":"cmd","name":"delete"})");
  EXPECT_EQ(session.mesh().n_vertices(), 12u);
  EXPECT_EQ(session.mesh().n_faces(), 5u);
  EXPECT_TRUE(selected_indices(session.selection().vertices).empty());
  // The order is kept: old vertex 10 is now 6.
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(6)),
            Point(static_cast<float>(-1.0 + 4.0 / 3), static_cast<float>(-1.0 + 4.0 / 3), 0.0f));
  apply_lines(session, {R"({"ev":"cmd","name":"undo"})"});
  EXPECT_EQ(selected_indices(session.selection().vertices), std::vector<uint32_t>{5});

  apply_lines(session, {R"({"ev":"cmd","name":"select-none"})",
                        R"({"ev":"cmd","name":"select","faces":[4]})"});
  edit_and_check_undo(session, R"({"ev":"cmd","name":"delete"})");
  EXPECT_EQ(session.mesh().n_vertices(), 16u);
  EXPECT_EQ(session.mesh().n_faces(), 8u);
  apply_lines(session, {R"({"ev":"cmd","name":"select-none","element":"face"})"});
  expect_refused(session, R"({"ev":"cmd","name":"delete"})",
                 "delete: nothing to delete: the selection is empty");
}

TEST(TopologyEdits, TheSelectionFollowsTheVerticesThatRemain) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})",
                        R"({"ev":"cmd","name":"select","vertices":[8]})",
                        R"({"ev":"cmd","name":"select","faces":[3]})",
                        R"({"ev":"cmd","name":"select","edges":[[1,4],[7,8]]})"});
  edit_and_check_undo(session, R"({"ev":"cmd","name":"split-edge","edges":[[1,4]]})");
  EXPECT_EQ(selected_indices(session.selection().vertices), std::vector<uint32_t>{8});
  // Face 3 did not change; edge 7-8 still exists; edge 1-4 was split and is gone.
  EXPECT_EQ(selected_indices(session.selection().faces), std::vector<uint32_t>{3});
  ASSERT_EQ(selected_indices(session.selection().edges).size(), 1u);
  const Mesh& mesh = session.mesh();
  const auto halfedge = mesh.halfedge_handle(
      mesh.edge_handle(static_cast<int>(selected_indices(session.selection().edges)[0])), 0);
  EXPECT_EQ(mesh.from_vertex_handle(halfedge).idx() + mesh.to_vertex_handle(halfedge).idx(), 15);
}

TEST(Merge, JoinsVerticesAtTheirCentroid) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})"});
  edit_and_check_undo(session, R"({"ev":"cmd","name":"merge","vertices":[1,0]})");
  ASSERT_EQ(session.mesh().n_vertices(), 8u);
  EXPECT_EQ(session.mesh().point(session.mesh().vertex_handle(0)), Point(-0.5f, -1.0f, 0.0f));
  EXPECT_EQ(face_vertices(session, 0), (std::vector<uint32_t>{0, 3, 2}));
  EXPECT_EQ(face_vertices(session, 1), (std::vector<uint32_t>{0, 1, 4, 3}));
  expect_refused(session, R"({"ev":"cmd","name":"merge","vertices":[2]})",
                 "merge: merging needs at least two vertices");
}

TEST(Merge, RefusesToMakeAFacePassThroughAVertexTwice) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})"});
  expect_refused(session, R"({"ev":"cmd","name":"merge","vertices":[0,4]})",
                 "merge: merging would make face 0 pass through one vertex twice");
}

TEST(Merge, RefusesToJoinTwoFansAtOneVertex) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"grid","segments":2})"});
  expect_refused(
      session, R"({"ev":"cmd","name":"merge","vertices":[0,8]})",
      "merge: the result would not be a valid mesh: vertex 0 would join faces that share "
      "only that vertex");
}

TEST(TopologyUndo, MemoryFollowsTheEditNotTheMesh) {
  Session session;
  apply_lines(session, {R"({"ev":"cmd","name":"primitive","shape":"icosphere","level":6})",
                        R"({"ev":"cmd","name":"select","edges":[[0,12]]})"});
  const size_t before = session.history().bytes();
  apply_lines(session, {R"({"ev":"cmd","name":"split-edge"})"});
  EXPECT_LT(session.history().bytes() - before, 400u);  // the mesh has 40962 vertices
}

}  // namespace
}  // namespace ballmouse::sculpt
