// The .vtp export read back with vtkXMLPolyDataReader: every array is there with the
// right length and values, boxes are lines, and a bad path is refused.
#include <gtest/gtest.h>

#include <vtkCellData.h>
#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataReader.h>

#include <cmath>
#include <filesystem>

#include "synthetic.h"
#include "viz/vtp_export.h"
#include "test_support/temp_dir.h"

namespace {

TEST(Vtp, ArraysRoundTrip) {
  const auto fx = viz_test::make_fixture(3000);
  const test_support::TempDir tmp("viz_vtp");
  const std::string path = tmp.at("scan.vtp");
  const viz::VtpStats st = viz::export_vtp(path, fx.scene, &fx.trace);
  EXPECT_EQ(st.scan_points, long(fx.scene.points.size()));
  EXPECT_EQ(st.tokens, long(fx.trace.token_c.size()));
  EXPECT_EQ(st.proposals, long(fx.trace.proposals.size()));
  EXPECT_EQ(st.box_lines, long(13 * fx.scene.boxes.size()));

  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  vtkPolyData* pd = r->GetOutput();
  ASSERT_NE(pd, nullptr);
  EXPECT_EQ(pd->GetNumberOfPoints(), st.points);
  EXPECT_EQ(pd->GetNumberOfLines(), st.box_lines);
  for (const char* name : {"kind", "height", "intensity", "a_i", "beta_i", "alpha"}) {
    vtkDataArray* a = pd->GetPointData()->GetArray(name);
    ASSERT_NE(a, nullptr) << name;
    EXPECT_EQ(a->GetNumberOfTuples(), st.points) << name;
  }
  ASSERT_NE(pd->GetCellData()->GetArray("box_class"), nullptr);
  // Scan point 0 keeps its height and intensity; token 0 its a_i; proposal 0 its alpha.
  vtkDataArray* h = pd->GetPointData()->GetArray("height");
  vtkDataArray* in = pd->GetPointData()->GetArray("intensity");
  vtkDataArray* a = pd->GetPointData()->GetArray("a_i");
  vtkDataArray* al = pd->GetPointData()->GetArray("alpha");
  vtkDataArray* b = pd->GetPointData()->GetArray("beta_i");
  EXPECT_FLOAT_EQ(float(h->GetTuple1(0)), fx.scene.points[0].z);
  EXPECT_FLOAT_EQ(float(in->GetTuple1(0)), fx.scene.points[0].intensity);
  const vtkIdType tok0 = st.scan_points;
  EXPECT_FLOAT_EQ(float(a->GetTuple1(tok0)), fx.trace.token_a[0]);
  const vtkIdType prop0 = st.scan_points + st.tokens;
  EXPECT_FLOAT_EQ(float(al->GetTuple1(prop0)), fx.trace.proposals[0].alpha);
  // beta_i of a token in N_ref is its beta; of the scan point that is that token, too.
  const int i_ref = fx.trace.beta_index[0];
  EXPECT_FLOAT_EQ(float(b->GetTuple1(tok0 + i_ref)), fx.trace.beta[0]);
  EXPECT_FLOAT_EQ(float(b->GetTuple1(vtkIdType(i_ref) * 8)), fx.trace.beta[0]);  // tokens are every 8th point
}

TEST(Vtp, SceneWithoutTraceHasNanScores) {
  const auto fx = viz_test::make_fixture(500);
  const test_support::TempDir tmp("viz_vtp_no_trace");
  const std::string path = tmp.at("scan.vtp");
  viz::export_vtp(path, fx.scene, nullptr);
  vtkNew<vtkXMLPolyDataReader> r;
  r->SetFileName(path.c_str());
  r->Update();
  EXPECT_TRUE(std::isnan(r->GetOutput()->GetPointData()->GetArray("a_i")->GetTuple1(0)));
}

TEST(Vtp, UnwritablePathIsAnError) {
  const auto fx = viz_test::make_fixture(200);
  EXPECT_THROW(viz::export_vtp("/nonexistent-dir/x.vtp", fx.scene, nullptr), std::runtime_error);
}

}  // namespace
