// Mesh files: byte-exact output, bit-exact round trips that keep the vertex order, files from
// other writers, clear errors for bad files, and atomic saves.
#include <gtest/gtest.h>

#include <cstring>
#include <limits>

#include "host/sculpt/byte_order.h"
#include "host/sculpt/encode_mesh.h"
#include "host/sculpt/load_mesh.h"
#include "host/sculpt/save_mesh.h"
#include "host/sculpt/uv_sphere.h"
#include "tests/sculpt/sculpt_test_support.h"

namespace ballmouse::sculpt {
namespace {

using testing::read_file;
using testing::TempDir;
using testing::write_file;

MeshArrays planar_quad() {
  MeshArrays arrays;
  arrays.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  arrays.add_face({0, 1, 2, 3});
  return arrays;
}

// Coordinates that need every digit, or none, to come back exactly.
MeshArrays awkward_mesh() {
  MeshArrays arrays;
  arrays.points = {{1.0f / 3.0f, -0.0f, 1e-30f},
                   {123456.79f, std::numeric_limits<float>::min(), -2.5f},
                   {-std::numeric_limits<float>::max(), 0.1f, 7.0f},
                   {0.0f, 1.0f, std::numeric_limits<float>::denorm_min()},
                   {5.0f, 5.0f, 5.0f}};  // a vertex without faces
  arrays.add_face({0, 1, 2});
  arrays.add_face({0, 2, 3});
  return arrays;
}

void expect_same_arrays(const MeshArrays& expected, const MeshArrays& actual) {
  ASSERT_EQ(actual.points.size(), expected.points.size());
  for (size_t i = 0; i < expected.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(testing::bits(actual.points[i][k]), testing::bits(expected.points[i][k]))
          << "vertex " << i << " coordinate " << k;
  EXPECT_EQ(actual.face_offsets, expected.face_offsets);
  EXPECT_EQ(actual.face_vertices, expected.face_vertices);
}

LoadResult read_text(const TempDir& dir, const std::string& name, const std::string& contents,
                     MeshArrays& arrays) {
  write_file(dir / name, contents);
  return read_mesh_file(dir / name, arrays);
}

LoadResult load_text(const TempDir& dir, const std::string& name, const std::string& contents,
                     Mesh& mesh) {
  write_file(dir / name, contents);
  MeshAdjacency adjacency;
  return load_mesh(dir / name, mesh, adjacency);
}

TEST(EncodeMesh, ObjIsByteExact) {
  EXPECT_EQ(encode_mesh(planar_quad(), MeshFormat::obj, false),
            "# ballmouse-sculpt\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n");
}

TEST(EncodeMesh, AsciiOffAndPlyAreByteExact) {
  EXPECT_EQ(encode_mesh(planar_quad(), MeshFormat::off, false),
            "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  EXPECT_EQ(encode_mesh(planar_quad(), MeshFormat::ply, false),
            "ply\nformat ascii 1.0\ncomment ballmouse-sculpt\nelement vertex 4\n"
            "property float x\nproperty float y\nproperty float z\nelement face 1\n"
            "property list uchar int vertex_indices\nend_header\n"
            "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
}

TEST(EncodeMesh, AsciiStlSplitsPolygonsIntoFans) {
  EXPECT_EQ(encode_mesh(planar_quad(), MeshFormat::stl, false),
            "solid ballmouse-sculpt\n"
            "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 1 1 0\n"
            " endloop\nendfacet\n"
            "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 1 0\n  vertex 0 1 0\n"
            " endloop\nendfacet\n"
            "endsolid ballmouse-sculpt\n");
}

TEST(EncodeMesh, BinaryPlyLayout) {
  const std::string bytes = encode_mesh(planar_quad(), MeshFormat::ply, true);
  const std::string header =
      "ply\nformat binary_little_endian 1.0\ncomment ballmouse-sculpt\nelement vertex 4\n"
      "property float x\nproperty float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  ASSERT_EQ(bytes.size(), header.size() + 4 * 12 + 1 + 4 * 4);
  EXPECT_EQ(bytes.substr(0, header.size()), header);
  const char* body = bytes.data() + header.size();
  EXPECT_EQ(read_scalar<float>(body + 12, ByteOrder::little), 1.0f);  // x of vertex 1
  EXPECT_EQ(static_cast<uint8_t>(body[48]), 4);
  EXPECT_EQ(read_scalar<int32_t>(body + 49 + 12, ByteOrder::little), 3);
}

TEST(EncodeMesh, BinaryStlLayout) {
  const std::string bytes = encode_mesh(planar_quad(), MeshFormat::stl, true);
  ASSERT_EQ(bytes.size(), 84u + 2u * 50u);
  EXPECT_NE(bytes.substr(0, 5), "solid");  // or readers take it for ASCII
  EXPECT_EQ(read_scalar<uint32_t>(bytes.data() + 80, ByteOrder::little), 2u);
  EXPECT_EQ(read_scalar<float>(bytes.data() + 84 + 8, ByteOrder::little), 1.0f);  // normal z
  EXPECT_EQ(read_scalar<float>(bytes.data() + 84 + 50 + 24, ByteOrder::little), 1.0f);
}

TEST(MeshFiles, RoundTripsKeepEveryBitAndTheVertexOrder) {
  const TempDir dir;
  const MeshArrays original = awkward_mesh();
  for (const char* name : {"m.obj", "m.off", "m.ply"})
    for (const bool binary : {false, true}) {
      SCOPED_TRACE(std::string(name) + (binary ? " binary" : " text"));
      std::vector<std::string> notices;
      ASSERT_EQ(save_mesh(original, dir / name, SaveOptions{binary}, notices), "");
      MeshArrays read;
      const LoadResult result = read_mesh_file(dir / name, read);
      ASSERT_TRUE(result.ok()) << result.error;
      expect_same_arrays(original, read);
    }
}

TEST(MeshFiles, StlRoundTripWeldsCornersInOrderOfFirstUse) {
  const TempDir dir;
  MeshArrays sphere;
  uv_sphere(6, 8, sphere);
  for (const bool binary : {false, true}) {
    std::vector<std::string> notices;
    ASSERT_EQ(save_mesh(sphere, dir / "s.stl", SaveOptions{binary}, notices), "");
    EXPECT_EQ(notices.size(), 1u);  // the quads are saved as triangle fans
    MeshArrays read;
    ASSERT_TRUE(read_mesh_file(dir / "s.stl", read).ok());
    // The sphere's faces use its vertices in order of first appearance, so the order survives.
    MeshArrays triangles;
    triangles.points = sphere.points;
    for (size_t f = 0; f < sphere.face_count(); ++f)
      for (size_t k = 1; k + 1 < sphere.face_size(f); ++k)
        triangles.add_face(
            {sphere.face_begin(f)[0], sphere.face_begin(f)[k], sphere.face_begin(f)[k + 1]});
    expect_same_arrays(triangles, read);
  }
}

TEST(MeshFiles, StlSaveSaysWhatItDrops) {
  const TempDir dir;
  std::vector<std::string> notices;
  ASSERT_EQ(save_mesh(awkward_mesh(), dir / "a.stl", SaveOptions{}, notices), "");
  ASSERT_EQ(notices.size(), 1u);
  EXPECT_EQ(notices[0], "STL stores triangles only: 1 vertices without faces are not saved");
}

TEST(MeshFiles, ReadsObjWithTextureAndNormalReferences) {
  const TempDir dir;
  MeshArrays arrays;
  const LoadResult result = read_text(dir, "t.obj",
                                      "# made elsewhere\nmtllib x.mtl\no thing\n"
                                      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                      "vt 0 0\nvn 0 0 1\ns off\n"
                                      "f 1/1/1 2/1/1 3/1/1\nf -4//1 -2//1 -1//1\nl 1 2\n",
                                      arrays);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(arrays.points.size(), 4u);
  EXPECT_EQ(arrays.face_vertices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
  ASSERT_EQ(result.notices.size(), 1u);
  EXPECT_EQ(result.notices[0],
            "ignored 1 OBJ lines that are neither vertices nor faces (first: line 13 'l')");
}

TEST(MeshFiles, ReadsOffWithCommentsCountsOnTheHeaderAndFaceColours) {
  const TempDir dir;
  MeshArrays arrays;
  const LoadResult result =
      read_text(dir, "t.off",
                "# a comment\nOFF 4 2 0\n0 0 0\n1 0 0 # trailing\n\n1 1 0\n0 1 0\n3 0 1 2\n"
                "3 0 2 3 255 0 0\n",
                arrays);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(arrays.points.size(), 4u);
  EXPECT_EQ(arrays.face_vertices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(MeshFiles, ReadsAsciiPlyWithOtherPropertiesAndElements) {
  const TempDir dir;
  MeshArrays arrays;
  const LoadResult result = read_text(
      dir, "t.ply",
      "ply\nformat ascii 1.0\ncomment from a scanner\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nproperty float nx\nproperty float ny\n"
      "property float nz\nproperty uchar red\nelement face 1\n"
      "property list uint int vertex_index\nproperty uchar flags\nelement edge 1\n"
      "property int vertex1\nproperty int vertex2\nend_header\n"
      "0 0 0 0 0 1 255\n2 0 0 0 0 1 0\n0 2 0.5 0 0 1 7\n3 0 1 2 9\n0 1\n",
      arrays);
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(arrays.points.size(), 3u);
  EXPECT_EQ(arrays.points[2], Point(0, 2, 0.5f));
  EXPECT_EQ(arrays.face_vertices, (std::vector<uint32_t>{0, 1, 2}));
  ASSERT_EQ(result.notices.size(), 1u);
  EXPECT_EQ(result.notices[0], "skipped the PLY element 'edge' (1 entries)");
}

TEST(MeshFiles, ReadsBigEndianPlyWithDoubleCoordinates) {
  const TempDir dir;
  std::string bytes =
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\n"
      "property double y\nproperty double z\nelement face 1\n"
      "property list ushort uint vertex_indices\nend_header\n";
  const double coordinates[9] = {0, 0, 0, 1.5, 0, 0, 0, -2, 0.25};
  for (const double c : coordinates)
    append_scalar(bytes, c, ByteOrder::big);
  append_scalar(bytes, uint16_t{3}, ByteOrder::big);
  for (const uint32_t v : {2u, 0u, 1u})
    append_scalar(bytes, v, ByteOrder::big);
  MeshArrays arrays;
  const LoadResult result = read_text(dir, "b.ply", bytes, arrays);
  ASSERT_TRUE(result.ok()) << result.error;
  ASSERT_EQ(arrays.points.size(), 3u);
  EXPECT_EQ(arrays.points[1], Point(1.5f, 0, 0));
  EXPECT_EQ(arrays.points[2], Point(0, -2, 0.25f));
  EXPECT_EQ(arrays.face_vertices, (std::vector<uint32_t>{2, 0, 1}));
}

TEST(MeshFiles, ReadsAsciiStlAndWeldsSharedCorners) {
  const TempDir dir;
  MeshArrays arrays;
  const LoadResult result = read_text(dir, "t.stl",
                                      "solid two\n facet normal 0 0 1\n  outer loop\n"
                                      "   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n"
                                      "  endloop\n endfacet\n facet normal 0 0 1\n  outer loop\n"
                                      "   vertex 0 0 0\n   vertex 1 1 0\n   vertex -0 1 0\n"
                                      "  endloop\n endfacet\nendsolid two\n",
                                      arrays);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(arrays.points.size(), 4u);
  EXPECT_EQ(arrays.face_vertices, (std::vector<uint32_t>{0, 1, 2, 0, 2, 3}));
}

TEST(MeshFiles, BinaryStlWhoseHeaderBeginsWithSolid) {
  const TempDir dir;
  std::string bytes = encode_mesh(planar_quad(), MeshFormat::stl, true);
  bytes.replace(0, 5, "solid");
  MeshArrays arrays;
  const LoadResult result = read_text(dir, "h.stl", bytes, arrays);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(arrays.points.size(), 4u);
  EXPECT_EQ(arrays.face_count(), 2u);
}

// Found by fuzz_read_stl: the corners of a facet skipped for its corner count stayed behind as
// vertices of no triangle, which no STL file can hold.
TEST(MeshFiles, AnAsciiStlFacetSkippedLeavesNoVertexBehind) {
  const TempDir dir;
  const std::string triangle = "  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n   vertex 1 1 0\n";
  const std::string segment = "  outer loop\n   vertex 5 5 5\n   vertex 6 6 6\n";
  Mesh mesh;
  const LoadResult result = load_text(
      dir, "s.stl", "solid s\n" + triangle + "  endloop\n" + segment + "  endloop\n", mesh);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(mesh.n_vertices(), 3u) << "the segment's corners are gone with it";
  EXPECT_EQ(mesh.n_faces(), 1u);
  EXPECT_EQ(result.notices, std::vector<std::string>{
                                "skipped 1 STL facets that do not have exactly three vertices"});
}

// Found by fuzz_read_ply: with no line break after end_header the body began past the end of the
// file, and the reader threw std::out_of_range.
TEST(MeshFiles, PlyHeaderEndingTheFileWithoutALineBreak) {
  const TempDir dir;
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex N\nproperty float x\n"
      "property float y\nproperty float z\nend_header";
  MeshArrays arrays;
  std::string text = header;
  text.replace(text.find('N'), 1, "1");
  EXPECT_EQ(read_text(dir, "one.ply", text, arrays).error,
            "'" + (dir / "one.ply").string() + "': the file ends inside vertex 0 of 1");
  text = header;
  text.replace(text.find('N'), 1, "0");
  const LoadResult empty = read_text(dir, "none.ply", text, arrays);
  EXPECT_TRUE(empty.ok()) << empty.error;
  EXPECT_TRUE(arrays.points.empty());
}

TEST(MeshFiles, LoadComputesUnitNormals) {
  const TempDir dir;
  write_file(dir / "q.obj", encode_mesh(planar_quad(), MeshFormat::obj, false));
  Mesh mesh;
  MeshAdjacency adjacency;
  ASSERT_TRUE(load_mesh(dir / "q.obj", mesh, adjacency).ok());
  for (const auto v : mesh.vertices())
    EXPECT_EQ(mesh.normal(v), Normal(0, 0, 1));
  EXPECT_EQ(mesh.normal(mesh.face_handle(0)), Normal(0, 0, 1));
}

struct BadFile {
  const char* name;
  std::string contents;
  std::string error;  // expected text of the error, after "'PATH': "
};

TEST(MeshFiles, BadFilesSayWhatIsWrongAndWhere) {
  const TempDir dir;
  std::string truncated_ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  truncated_ply += std::string(12 * 2 + 5, '\0');
  std::string huge_ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  huge_ply += std::string(24, '\0');
  std::string short_stl(84 + 10, '\0');
  short_stl[80] = 3;
  const std::vector<BadFile> cases = {
      {"a.obj", "v 0 0 0\nv 1 2\n", "line 2: a vertex needs three finite numbers: 'v 1 2'"},
      {"b.obj", "v 0 0 nan\n", "line 1: a vertex needs three finite numbers: 'v 0 0 nan'"},
      {"c.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n",
       "line 4: bad vertex reference '0' (OBJ counts vertices from 1, or from -1 backwards)"},
      {"d.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", "the file ends after 2 of 3 vertices"},
      {"e.off", "PLY\n", "line 1: not an OFF file: expected OFF, COFF, NOFF or STOFF, found 'PLY'"},
      {"f.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
       "line 6: face 0 needs 3 vertex indices: '3 0 1'"},
      {"g.ply", truncated_ply, "the file ends inside vertex 2 of 3"},
      {"h.ply", huge_ply, "the file ends inside vertex 2 of 2000000000"},
      {"i.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n",
       "the vertex element has no x, y and z properties"},
      {"j.ply", "ply\nformat ascii 1.0\nelement vertex 1\n", "the header has no 'end_header' line"},
      {"k.ply", "solid\n", "not a PLY file: the first line is not 'ply'"},
      {"l.stl", short_stl,
       "binary STL header announces 3 triangles (234 bytes) but the file has 94 bytes"},
      {"m.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 1 2\n",
       "line 4: a vertex needs three finite numbers: 'vertex 1 2'"},
      {"n.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n",
       "the file ends inside a facet"},
      {"o.ply", "", "the file is empty"},
      {"p.obj", "", "the file is empty"},
  };
  for (const BadFile& bad : cases) {
    MeshArrays arrays;
    const LoadResult result = read_text(dir, bad.name, bad.contents, arrays);
    EXPECT_EQ(result.error, "'" + (dir / bad.name).string() + "': " + bad.error) << bad.name;
  }
}

TEST(MeshFiles, MissingFilesUnknownFormatsAndDirectories) {
  const TempDir dir;
  MeshArrays arrays;
  const std::string missing = (dir / "missing.obj").string();
  EXPECT_EQ(read_mesh_file(missing, arrays).error,
            "cannot read '" + missing + "': No such file or directory");
  write_file(dir / "x.xyz", "1 2 3\n");
  EXPECT_EQ(read_mesh_file(dir / "x.xyz", arrays).error,
            "cannot load '" + (dir / "x.xyz").string() +
                "': unknown format '.xyz' (use .obj, .off, .ply or .stl)");
  std::filesystem::create_directory(dir / "folder.ply");
  EXPECT_EQ(read_mesh_file(dir / "folder.ply", arrays).error,
            "cannot load '" + (dir / "folder.ply").string() + "': it is a directory");
  Mesh mesh;
  MeshAdjacency adjacency;
  write_file(dir / "comment.obj", "# no vertex here\n");
  EXPECT_EQ(load_mesh(dir / "comment.obj", mesh, adjacency).error,
            "'" + (dir / "comment.obj").string() + "' has no vertices");
}

TEST(MeshFiles, PartlyInvalidInputLoadsWithACountOfWhatWasSkipped) {
  const TempDir dir;
  Mesh mesh;
  // Three triangles on the edge 0-1: the third cannot join a manifold mesh. Then a face that
  // repeats a vertex, one with two vertices and one with a vertex that does not exist.
  const LoadResult result = load_text(dir, "n.obj",
                                      "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 -1 0\nv 0 0 1\n"
                                      "f 1 2 3\nf 2 1 4\nf 1 2 5\nf 1 2 1\nf 1 2\nf 1 2 9\n",
                                      mesh);
  ASSERT_TRUE(result.ok()) << result.error;
  EXPECT_EQ(mesh.n_faces(), 2u);
  EXPECT_EQ(mesh.n_vertices(), 5u);  // nothing duplicated to "fix" the bad face
  ASSERT_EQ(result.notices.size(), 1u);
  EXPECT_EQ(result.notices[0],
            "'" + (dir / "n.obj").string() +
                "': skipped 4 of 6 faces: 1 would make the mesh non-manifold (complex edge or "
                "vertex), 1 repeat a vertex, 1 refer to a vertex that does not exist, 1 have fewer "
                "than three vertices; first: face 2 (vertices 0 1 4) would make the mesh "
                "non-manifold (complex edge or vertex)");
  EXPECT_TRUE(testing::mesh_is_valid(mesh));
}

TEST(AtomicSave, ReplacesTheWholeFileAndLeavesNothingElse) {
  const TempDir dir;
  write_file(dir / "m.obj", std::string(100000, 'x'));
  std::vector<std::string> notices;
  ASSERT_EQ(save_mesh(planar_quad(), dir / "m.obj", SaveOptions{}, notices), "");
  EXPECT_EQ(read_file(dir / "m.obj"), encode_mesh(planar_quad(), MeshFormat::obj, false));
  size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path()))
    ++files;
  EXPECT_EQ(files, 1u);
}

TEST(AtomicSave, FailuresNameThePathAndTheReasonAndTouchNothing) {
  const TempDir dir;
  std::vector<std::string> notices;
  const std::filesystem::path nowhere = dir / "no-such-dir" / "m.ply";
  const std::string error = save_mesh(planar_quad(), nowhere, SaveOptions{}, notices);
  EXPECT_NE(error.find("cannot create"), std::string::npos) << error;
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
  EXPECT_FALSE(std::filesystem::exists(dir / "no-such-dir"));

  // The rename over a directory fails after the data was written: the temporary file goes.
  std::filesystem::create_directory(dir / "taken.ply");
  write_file(dir / "taken.ply" / "keep", "keep");
  const std::string rename_error =
      save_mesh(planar_quad(), dir / "taken.ply", SaveOptions{}, notices);
  EXPECT_EQ(rename_error.rfind("cannot replace '" + (dir / "taken.ply").string() + "': ", 0), 0u)
      << rename_error;
  EXPECT_EQ(read_file(dir / "taken.ply" / "keep"), "keep");
  size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path()))
    ++files;
  EXPECT_EQ(files, 1u);

  EXPECT_EQ(save_mesh(planar_quad(), dir / "m.dae", SaveOptions{}, notices),
            "cannot save '" + (dir / "m.dae").string() +
                "': unknown format '.dae' (use .obj, .off, .ply or .stl)");
}

}  // namespace
}  // namespace ballmouse::sculpt
