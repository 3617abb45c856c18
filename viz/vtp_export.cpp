// Scan + trace -> .vtp with vtkXMLPolyDataWriter (binary, zlib-compressed appended data).
#include "viz/vtp_export.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkFloatArray.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <unordered_map>
#include <vector>

#include "model/output_file.h"

namespace viz {
namespace {

constexpr float kNan = std::numeric_limits<float>::quiet_NaN();
constexpr float kNearest = 1.5f;  // metres: a scan point takes the a_i of a token this close

// Tokens on a 1.5 m grid for the nearest-token look-up.
class TokenGrid {
 public:
  explicit TokenGrid(const std::vector<model::Vec2f>& c) : c_(c) {
    for (size_t i = 0; i < c.size(); ++i) cells_[key(cell(c[i][0]), cell(c[i][1]))].push_back(int(i));
  }
  int nearest(float x, float y) const {
    const int cx = cell(x), cy = cell(y);
    int best = -1;
    float bd = kNearest * kNearest;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (int i : it->second) {
          const float ex = c_[size_t(i)][0] - x, ey = c_[size_t(i)][1] - y, d = ex * ex + ey * ey;
          if (d <= bd) {
            bd = d;
            best = i;
          }
        }
      }
    return best;
  }

 private:
  static int cell(float v) { return int(std::floor(v / kNearest)); }
  static long long key(int x, int y) { return (long long)(x) * 1000003LL + y; }
  const std::vector<model::Vec2f>& c_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace

VtpStats export_vtp(const std::string& path, const model::Scene& scene, const model::Trace* trace) {
  model::OutputFile file(path);  // refuses a bad destination before anything is built
  VtpStats st;
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToFloat();
  vtkNew<vtkCellArray> verts, lines;
  vtkNew<vtkIntArray> kind;
  kind->SetName("kind");
  vtkNew<vtkFloatArray> height, intensity, a_i, beta_i, alpha;
  height->SetName("height");
  intensity->SetName("intensity");
  a_i->SetName("a_i");
  beta_i->SetName("beta_i");
  alpha->SetName("alpha");

  std::vector<float> beta_of_token;
  if (trace) {
    beta_of_token.assign(trace->token_c.size(), 0.0f);
    for (size_t n = 0; n < trace->beta_index.size() && n < trace->beta.size(); ++n) {
      const int i = trace->beta_index[n];
      if (i < 0 || size_t(i) >= beta_of_token.size())
        throw std::runtime_error(path + ": trace " + trace->qa_id + ": beta index " + std::to_string(i) +
                                 " outside the point tokens");
      beta_of_token[size_t(i)] = trace->beta[n];
    }
  }
  auto add_vertex = [&](float x, float y, float z, int k, float inten, float a, float b, float al) {
    const vtkIdType id = pts->InsertNextPoint(x, y, z);
    verts->InsertNextCell(1);
    verts->InsertCellPoint(id);
    kind->InsertNextValue(k);
    height->InsertNextValue(z);
    intensity->InsertNextValue(inten);
    a_i->InsertNextValue(a);
    beta_i->InsertNextValue(b);
    alpha->InsertNextValue(al);
    return id;
  };

  if (trace && trace->token_a.size() != trace->token_c.size())
    throw std::runtime_error(path + ": trace " + trace->qa_id + ": tokens.a and tokens.c differ in length");
  std::unique_ptr<TokenGrid> grid(trace ? new TokenGrid(trace->token_c) : nullptr);
  for (const auto& p : scene.points) {
    float a = kNan, b = kNan;
    if (grid) {
      const int t = grid->nearest(p.x, p.y);
      if (t >= 0) {
        a = trace->token_a[size_t(t)];
        b = beta_of_token[size_t(t)];
      }
    }
    add_vertex(p.x, p.y, p.z, 0, p.intensity, a, b, kNan);
    ++st.scan_points;
  }
  if (trace) {
    for (size_t i = 0; i < trace->token_c.size(); ++i, ++st.tokens)
      add_vertex(trace->token_c[i][0], trace->token_c[i][1], 0, 1, kNan, trace->token_a[i], beta_of_token[i], kNan);
    for (const auto& pr : trace->proposals) {
      add_vertex(pr.p[0], pr.p[1], 0, 2, kNan, kNan, kNan, pr.alpha);
      add_vertex(pr.o[0], pr.o[1], 0, 3, kNan, kNan, kNan, pr.alpha);
      ++st.proposals;
    }
  }
  const vtkIdType n_verts = pts->GetNumberOfPoints();

  // Boxes: 8 corners each (kind 4), 12 edges + a heading tick as line cells.
  vtkNew<vtkIntArray> box_class, box_index;
  box_class->SetName("box_class");
  box_index->SetName("box_index");
  for (vtkIdType i = 0; i < n_verts; ++i) {
    box_class->InsertNextValue(-2);
    box_index->InsertNextValue(-1);
  }
  for (size_t bi = 0; bi < scene.boxes.size(); ++bi) {
    const model::Box& b = scene.boxes[bi];
    const double c = std::cos(b.yaw), s = std::sin(b.yaw);
    vtkIdType id[8];
    for (int k = 0; k < 8; ++k) {
      const double u = ((k & 1) ? 0.5 : -0.5) * b.l, v = ((k & 2) ? 0.5 : -0.5) * b.w, w = ((k & 4) ? 0.5 : -0.5) * b.h;
      id[k] = pts->InsertNextPoint(b.x + c * u - s * v, b.y + s * u + c * v, b.z + w);
      kind->InsertNextValue(4);
      height->InsertNextValue(float(b.z + w));
      intensity->InsertNextValue(kNan);
      a_i->InsertNextValue(kNan);
      beta_i->InsertNextValue(kNan);
      alpha->InsertNextValue(kNan);
    }
    const int edges[12][2] = {{0, 1}, {1, 3}, {3, 2}, {2, 0}, {4, 5}, {5, 7}, {7, 6}, {6, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};
    for (const auto& e : edges) {
      lines->InsertNextCell(2);
      lines->InsertCellPoint(id[e[0]]);
      lines->InsertCellPoint(id[e[1]]);
    }
    // Heading tick: bottom centre to the middle of the front bottom edge.
    const vtkIdType c0 = pts->InsertNextPoint(b.x, b.y, b.z - 0.5 * b.h);
    const vtkIdType c1 = pts->InsertNextPoint(b.x + c * 0.5 * b.l, b.y + s * 0.5 * b.l, b.z - 0.5 * b.h);
    for (int k = 0; k < 2; ++k) {
      kind->InsertNextValue(4);
      height->InsertNextValue(float(b.z - 0.5 * b.h));
      intensity->InsertNextValue(kNan);
      a_i->InsertNextValue(kNan);
      beta_i->InsertNextValue(kNan);
      alpha->InsertNextValue(kNan);
    }
    lines->InsertNextCell(2);
    lines->InsertCellPoint(c0);
    lines->InsertCellPoint(c1);
    for (int k = 0; k < 13; ++k) {
      box_class->InsertNextValue(int(b.cls));
      box_index->InsertNextValue(int(bi));
    }
    st.box_lines += 13;
  }

  vtkNew<vtkPolyData> poly;
  poly->SetPoints(pts);
  poly->SetVerts(verts);
  poly->SetLines(lines);
  for (vtkDataArray* a : {static_cast<vtkDataArray*>(kind.Get()), static_cast<vtkDataArray*>(height.Get()),
                          static_cast<vtkDataArray*>(intensity.Get()), static_cast<vtkDataArray*>(a_i.Get()),
                          static_cast<vtkDataArray*>(beta_i.Get()), static_cast<vtkDataArray*>(alpha.Get())})
    poly->GetPointData()->AddArray(a);
  poly->GetCellData()->AddArray(box_class);
  poly->GetCellData()->AddArray(box_index);
  st.points = pts->GetNumberOfPoints();

  vtkNew<vtkXMLPolyDataWriter> w;
  w->WriteToOutputStringOn();
  w->SetInputData(poly);
  w->SetDataModeToAppended();
  w->SetCompressorTypeToZLib();
  if (w->Write() != 1) throw std::runtime_error(path + ": vtkXMLPolyDataWriter failed");
  file.write(w->GetOutputString());
  file.commit();
  return st;
}

}  // namespace viz
