// SpatialLiDAR-LM hyper-parameters (docs/model.md sections 1-4) as a plain struct, torch-free.
// A checkpoint stores its NetConfig as JSON so a loaded model is rebuilt exactly.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace model {

// How the coordinate of a grounded answer is produced (docs/model.md, Table III).
// This project's variants beyond the paper (docs/model.md), each prl_keype plus:
//  prl_keype_offset       a learned, bounded offset that lets p^ leave the convex hull of N_ref;
//  prl_keype_hops         a supervised <loc> readout per hop (reference, intermediate) before
//                         the answer, whose retrieved proposal is fed back as the next input;
//  prl_keype_hops_offset  both.
enum class Variant { language_ce, smooth_l1, prl, prl_keype, prl_keype_offset, prl_keype_hops, prl_keype_hops_offset };

const char* variant_name(Variant v);                           // "prl_keype"
std::optional<Variant> variant_from_name(const std::string& name);
inline bool variant_uses_key_pe(Variant v) {
  return v == Variant::prl_keype || v == Variant::prl_keype_offset || v == Variant::prl_keype_hops ||
         v == Variant::prl_keype_hops_offset;
}
inline bool variant_uses_prl(Variant v) { return v == Variant::prl || variant_uses_key_pe(v); }
inline bool variant_has_offset(Variant v) { return v == Variant::prl_keype_offset || v == Variant::prl_keype_hops_offset; }
inline bool variant_has_hops(Variant v) { return v == Variant::prl_keype_hops || v == Variant::prl_keype_hops_offset; }

struct NetConfig {
  Variant variant = Variant::prl_keype;
  uint64_t seed = 1;

  // --- point encoder (PTv3-style) ---
  float grid_size = 0.4f;               // input grid sampling, metres
  std::vector<int> enc_channels{32, 64, 96};  // per stage; stage s>0 starts with a x2 grid pooling
  std::vector<int> enc_depths{1, 1, 2};       // transformer blocks per stage
  int enc_heads = 4;
  int patch_size = 64;                  // attention patch length in serialized order
  float range_xy = 54.0f;               // points outside |x|,|y| <= range_xy are dropped
  // Points closer than this to the sensor (BEV) are dropped: the ego vehicle's own roof and the
  // no-return placeholders a nuScenes scan holds near the origin (the devkit's remove_close).
  float near_range = 1.6f;
  float range_z_min = -4.0f, range_z_max = 4.0f;
  // The height input of each point [ours]: false = its sensor-frame z (the paper's), true = its
  // height above the ground level of its 4 m cell (model/analysis/ground.h, reach 1), so that
  // a road that rises or falls away from the sensor does not change what an object looks like.
  bool height_above_ground = false;
  int num_seg_classes = 32;             // pretraining head: nuScenes lidarseg category indices
  // Pretraining's cross-entropy weight of the QA-class (foreground) categories, against 1 for
  // every other category. Rare in a scan, they are weighted up; the higher the weight, the more
  // of what the head has not seen (a real street's clutter) it calls foreground.
  float seg_foreground_weight = 4.0f;
  int max_tokens = 768;                 // cap on point tokens P handed to the LM / PRL

  // --- projector + LM (decoder-only, pre-norm, causal) ---
  int d_model = 128;
  int lm_layers = 4;
  int lm_heads = 4;
  int d_ff = 384;
  int max_text_len = 48;                // question + answer tokens
  int fourier_bands_c = 6;              // Fourier features of c_i added at the projector

  // --- PRL (docs/model.md) ---
  int M = 96;
  float r_nms = 2.0f;
  float r_agg = 2.5f;
  float eta = 0.1f;
  int B = 6;
  float R = 54.0f;
  int d_attn = 64;
  int min_ref_points = 3;               // fewer than this in N_ref -> fall back to p~
  // Foreground seed gate [ours]: NMS seeds only from tokens whose foreground probability (the
  // segmentation head's) is at least this; 0 = the paper's seeds from every token.
  float seed_min_fg = 0.0f;
  // Objectness seed gate [ours]: NMS seeds only from tokens over an object-like BEV cluster
  // of the scan (model/analysis/objectness.h: compact, and no taller than a truck), so that
  // walls, fences, hedges and canopies cannot become proposals; false = the paper's seeds.
  bool seed_objectness = false;
  // Class evidence [ours]: each token's class probabilities from the pretrained segmentation
  // head (softmax over the num_seg_classes lidarseg categories) enter the proposal keys
  // (k_j += W_c pi_j, pi_j aggregated like f_j) and the LM prefix (+= W_cls pi_i). Both
  // projections start at zero, so a model continued with it begins exactly as it was; false =
  // the paper's keys and prefix.
  bool class_evidence = false;
  // prl_keype_offset only: p^ += offset_bound * tanh(MLP([h_loc, f_j*, phi(p^)])), so each
  // component of the offset lies within [-offset_bound, offset_bound] metres.
  float offset_bound = 3.0f;

  // --- losses (docs/model.md) ---
  float lambda_prl = 0.5f;
  float lambda_con = 0.5f;
  float tau = 0.07f;
  float pos_box_margin = 0.5f;          // P+ : box enlarged by this along each horizontal axis
  float pos_radius_no_box = 2.0f;       // P+ when the box is unknown

  // --- optimisation ---
  float lr_lm = 2e-4f;                  // LM, projector, heads
  float lr_encoder = 1e-5f;             // pretrained encoder (0 with a frozen encoder)
  float weight_decay = 0.01f;
  float warmup_ratio = 0.03f;
  float adam_beta1 = 0.9f, adam_beta2 = 0.95f;
  int epochs = 2;
  int scans_per_step = 4;               // keyframes per optimiser step (their questions grouped)
  bool freeze_encoder = true;           // cached point tokens; see docs/model.md
  float grad_clip = 1.0f;
};

// The default (shipped) configuration and the CI-sized one.
NetConfig default_config();
NetConfig tiny_config();

std::string config_to_json(const NetConfig& c);
// Throws std::runtime_error naming `where` and the field that is missing or invalid.
NetConfig config_from_json(const std::string& json, const std::string& where);
// "default" | "tiny" | a path to a JSON file (fields absent from it keep their defaults).
NetConfig load_config(const std::string& name_or_path);

}  // namespace model
