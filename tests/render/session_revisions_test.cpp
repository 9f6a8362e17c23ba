// The session's change tracking, which the renderer's uploads rely on.
#include <gtest/gtest.h>

#include "host/sculpt/session.h"
#include "tests/render/render_test_support.h"

namespace ballmouse::app {
namespace {

using testing::apply_line;
using Revisions = sculpt::Session::Revisions;

void expect_changed(const Revisions& before, const Revisions& after, bool topology, bool geometry,
                    bool selection, bool deformation) {
  EXPECT_EQ(after.topology != before.topology, topology);
  EXPECT_EQ(after.geometry != before.geometry, geometry);
  EXPECT_EQ(after.selection != before.selection, selection);
  EXPECT_EQ(after.deformation != before.deformation, deformation);
}

TEST(SessionRevisions, EachEditAdvancesTheCountersOfWhatItChanged) {
  sculpt::Session session;
  Revisions last = session.revisions();
  auto step = [&](const std::string& line, bool topology, bool geometry, bool selection,
                  bool deformation) {
    apply_line(session, line);
    SCOPED_TRACE(line);
    expect_changed(last, session.revisions(), topology, geometry, selection, deformation);
    last = session.revisions();
  };
  step(R"({"ev":"cmd","name":"primitive","shape":"grid","segments":4})", true, true, true, false);
  step(R"({"ev":"motion","axes":[10,0,0,0,30,0]})", false, false, false, false);
  step(R"({"ev":"cmd","name":"select","vertices":[6,7]})", false, false, true, false);
  // The apex joins the selection.
  step(R"({"ev":"cmd","name":"deform","apex":12,"offset":[0,0,0.2]})", false, true, true, true);
  step(R"({"ev":"cmd","name":"deform","apex":12,"offset":[0,0,0.3]})", false, true, false, false);
  step(R"({"ev":"cmd","name":"commit"})", false, true, false, true);
  step(R"({"ev":"cmd","name":"undo"})", false, true, true, false);
  step(R"({"ev":"cmd","name":"select-none"})", false, false, true, false);
  step(R"({"ev":"cmd","name":"split-edge","edges":[[0,1]]})", true, true, true, false);
}

TEST(SessionRevisions, TheDeformationSpanCoversItsWholeRun) {
  sculpt::Session session;
  apply_line(session, R"({"ev":"cmd","name":"primitive","shape":"grid","segments":4})");
  EXPECT_FALSE(session.deformation_span().has_value());
  const uint64_t rest = session.revisions().geometry;
  apply_line(session, R"({"ev":"cmd","name":"deform","apex":12,"offset":[0,0,0.2]})");
  ASSERT_TRUE(session.deformation_span().has_value());
  EXPECT_EQ(session.deformation_span()->first_revision, rest);
  EXPECT_EQ(session.deformation_span()->last_revision, session.revisions().geometry);
  ASSERT_EQ(session.deformation_span()->moved_runs.size(), 1u);
  EXPECT_EQ(session.deformation_span()->moved_runs[0].first_vertex, 12u);
  apply_line(session, R"({"ev":"cmd","name":"commit"})");
  ASSERT_TRUE(session.deformation_span().has_value());
  EXPECT_EQ(session.deformation_span()->first_revision, rest);
  EXPECT_EQ(session.deformation_span()->last_revision, session.revisions().geometry);
  // Undo changes geometry outside any span.
  apply_line(session, R"({"ev":"cmd","name":"undo"})");
  EXPECT_NE(session.deformation_span()->last_revision, session.revisions().geometry);
  apply_line(session, R"({"ev":"cmd","name":"primitive","shape":"cube"})");
  EXPECT_FALSE(session.deformation_span().has_value());
}

}  // namespace
}  // namespace ballmouse::app
