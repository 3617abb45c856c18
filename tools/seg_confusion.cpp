// How well the encoder's segmentation head tells the classes apart where the network looks:
// for every point token inside an annotated box, the box's class against the class the head
// gives the token (argmax over the lidarseg categories, grouped into the 8 QA classes, barrier,
// traffic cone and everything else). The PRL keys and the LM's class words read these tokens,
// so a class the head confuses at the tokens is one retrieval cannot tell apart either
// (docs/model.md, "Class evidence").
//
//   sl_seg_confusion DATAROOT CHECKPOINT [SPLIT [MAX_SCANS]]   (SPLIT: val | train | all)
//
// CHECKPOINT: a trained model or an encoder of `spatiallidar pretrain-encoder`.
//
// Prints a Markdown table: one row per box class (and "other" for tokens in no box), the share
// of its tokens by the head's class, and the token count.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "model/classes.h"
#include "model/dataset.h"
#include "model/net/checkpoint.h"
#include "model/net/spatial_lm.h"
#include "model/sim/sim_world.h"

namespace {

constexpr int kGroups = 11;
constexpr const char* kGroupNames[kGroups] = {"pedestrian", "bicycle", "bus",     "car",          "construction_vehicle",
                                              "motorcycle", "trailer", "truck",   "barrier",      "traffic_cone",
                                              "other"};

// A nuScenes category name -> group: its QA class, barrier, traffic cone or other.
int group_of_category(const std::string& category) {
  const model::ObjectClass c = model::class_from_nuscenes_category(category);
  if (c != model::ObjectClass::none) {
    const std::string n(model::class_name(c));
    for (int g = 0; g < 8; ++g)
      if (n == kGroupNames[g]) return g;
  }
  if (category == "movable_object.barrier") return 8;
  if (category == "movable_object.trafficcone") return 9;
  return 10;
}

// The lidarseg category index the head predicts -> group (the simulator writes the
// nuScenes-lidarseg list, model/sim/sim_world.h).
int group_of_lidarseg(int64_t k) {
  const auto& names = model::lidarseg_category_names();
  return k >= 0 && k < static_cast<int64_t>(names.size()) ? group_of_category(names[k]) : 10;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DATAROOT CHECKPOINT [val|train|all [MAX_SCANS]]\n", argv[0]);
    return 2;
  }
  try {
    const std::string split = argc > 3 ? argv[3] : "val";
    const long max_scans = argc > 4 ? std::strtol(argv[4], nullptr, 10) : 400;
    if (split != "val" && split != "train" && split != "all") throw std::runtime_error("split: expected val, train or all, got " + split);
    if (max_scans <= 0) throw std::runtime_error(std::string("MAX_SCANS: expected a whole number > 0, got ") + argv[4]);
    const auto ck = model::net::read_checkpoint(argv[2]);
    model::Tokenizer tok;
    model::net::SpatialLm m(ck.config, tok);
    // A trained model, or an encoder checkpoint of pretrain-encoder (its tensors are the model's
    // "encoder." ones).
    model::net::load_tensors(*m, ck, argv[2], ck.kind == "encoder" ? "encoder." : "");
    m->eval();
    torch::NoGradGuard no_grad;
    model::LoadOptions lo;
    lo.dataroot = argv[1];
    auto ds = model::load_dataset(lo);
    long counts[kGroups][kGroups] = {};
    long scans = 0;
    for (auto& s : ds.keyframes) {
      if (split != "all" && s.split != split && !(split == "val" && s.split == "mini_val") &&
          !(split == "train" && s.split == "mini_train"))
        continue;
      if (scans >= max_scans) break;
      ++scans;
      model::load_points(s);
      const auto in = model::net::scan_to_input(s.points, m->cfg);
      const auto out = m->encoder->forward(in);
      const auto t = m->encoder->select_tokens(out, in);
      const auto head = out.seg_logits.index_select(0, t.index).argmax(1);
      const auto c = t.c.contiguous();
      const auto ca = c.accessor<float, 2>();
      const auto ha = head.accessor<int64_t, 1>();
      for (int64_t k = 0; k < c.size(0); ++k) {
        int row = 10;
        for (const auto& b : s.boxes)
          if (b.contains_xy(ca[k][0], ca[k][1])) {
            row = group_of_category(b.category);
            break;
          }
        ++counts[row][group_of_lidarseg(ha[k])];
      }
      s.points.clear();
    }
    std::printf("%ld scans (%s), checkpoint %s: point tokens by the class of the box they lie in (rows) and the "
                "segmentation head's class (columns), %% of the row\n\n| box \\ head |",
                scans, split.c_str(), argv[2]);
    for (const char* g : kGroupNames) std::printf(" %s |", g);
    std::printf(" tokens |\n|---|");
    for (int g = 0; g <= kGroups; ++g) std::printf("---|");
    std::printf("\n");
    for (int r = 0; r < kGroups; ++r) {
      long n = 0;
      for (long v : counts[r]) n += v;
      if (n == 0) continue;
      std::printf("| %s |", kGroupNames[r]);
      for (int g = 0; g < kGroups; ++g) std::printf(r == g ? " **%.1f** |" : " %.1f |", 100.0 * counts[r][g] / n);
      std::printf(" %ld |\n", n);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sl_seg_confusion: error: %s\n", e.what());
    return 1;
  }
}
