#include "engine/fusion/fusion_params.h"

#include <cmath>
#include <sstream>

#include "engine/core/error.h"

namespace headscan::fusion {

std::string toString(BlendMode mode) {
  return mode == BlendMode::Absolute ? "absolute" : "relative";
}

nlohmann::json FusionParams::toJson() const {
  nlohmann::json j;
  nlohmann::json origin = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    if (std::isfinite(volume.origin_m[i]))
      origin.push_back(volume.origin_m[i]);
    else
      origin.push_back(nullptr);
  }
  j["volume"] = {{"resolution", volume.resolution},
                 {"voxel_size_m", volume.voxel_size_m},
                 {"origin_m", origin},
                 {"truncation_m", volume.truncation_m},
                 {"max_weight", volume.max_weight}};
  j["filter"] = {{"radius_px", filter.radius_px},
                 {"sigma_space_px", filter.sigma_space_px},
                 {"sigma_depth_m", filter.sigma_depth_m},
                 {"edge_jump_per_m", filter.edge_jump_per_m},
                 {"edge_keep_near", filter.edge_keep_near},
                 {"edge_near_min_gap", filter.edge_near_min_gap},
                 {"edge_near_weight", filter.edge_near_weight}};
  j["icp"] = {{"levels", icp.levels},
              {"iterations", {icp.iterations[0], icp.iterations[1], icp.iterations[2]}},
              {"max_distance_m", icp.max_distance_m},
              {"max_normal_angle_deg", icp.max_normal_angle_deg},
              {"convergence_translation_m", icp.convergence_translation_m},
              {"convergence_rotation_rad", icp.convergence_rotation_rad},
              {"finest_stride", icp.finest_stride},
              {"huber_delta_m", icp.huber_delta_m},
              {"point_sigma_m", icp.point_sigma_m}};
  j["loss"] = {{"min_inlier_ratio", loss.min_inlier_ratio},
               {"max_rms_residual_m", loss.max_rms_residual_m},
               {"max_translation_jump_m", loss.max_translation_jump_m},
               {"max_rotation_jump_deg", loss.max_rotation_jump_deg},
               {"min_valid_fraction", loss.min_valid_fraction}};
  j["pose"] = {{"use_hardware", pose.use_hardware},
               {"prior_in_icp", pose.prior_in_icp},
               {"prior_sigma_rotation_deg", pose.prior_sigma_rotation_deg},
               {"prior_sigma_translation_m", pose.prior_sigma_translation_m},
               {"prior_sigma_scale", pose.prior_sigma_scale},
               {"absolute_prior_scale", pose.absolute_prior_scale},
               {"absolute_prior_tilt", pose.absolute_prior_tilt},
               {"camera_up_frames", pose.camera_up_frames},
               {"icp_weight", pose.icp_weight},
               {"hardware_weight", pose.hardware_weight},
               {"mode", toString(pose.mode)}};
  j["fill"] = {{"max_hole_m", fill.max_hole_m},
               {"tolerance_m", fill.tolerance_m},
               {"max_incidence_deg", fill.max_incidence_deg},
               {"min_frames", fill.min_frames}};
  return j;
}

namespace {

template <typename T>
void readField(const nlohmann::json& obj, const char* key, T& out, const std::string& source,
               const std::string& path) {
  if (!obj.contains(key)) return;
  try {
    out = obj.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(source, "field '" + path + "." + key + "' has the wrong type");
  }
}

}  // namespace

FusionParams FusionParams::fromJson(const nlohmann::json& j, const std::string& source) {
  FusionParams p;
  if (!j.is_object()) throw InputError(source, "reconstruction parameters must be a JSON object");
  if (j.contains("volume")) {
    const auto& v = j["volume"];
    readField(v, "resolution", p.volume.resolution, source, "volume");
    readField(v, "voxel_size_m", p.volume.voxel_size_m, source, "volume");
    readField(v, "truncation_m", p.volume.truncation_m, source, "volume");
    readField(v, "max_weight", p.volume.max_weight, source, "volume");
    if (v.contains("origin_m")) {
      const auto& o = v["origin_m"];
      if (!o.is_array() || o.size() != 3)
        throw InputError(source, "field 'volume.origin_m' must be an array of 3 numbers or nulls");
      for (int i = 0; i < 3; ++i) {
        if (o[i].is_null())
          p.volume.origin_m[i] = std::numeric_limits<double>::quiet_NaN();
        else if (o[i].is_number())
          p.volume.origin_m[i] = o[i].get<double>();
        else
          throw InputError(source, "field 'volume.origin_m' must hold numbers or nulls");
      }
    }
  }
  if (j.contains("filter")) {
    const auto& f = j["filter"];
    readField(f, "radius_px", p.filter.radius_px, source, "filter");
    readField(f, "sigma_space_px", p.filter.sigma_space_px, source, "filter");
    readField(f, "sigma_depth_m", p.filter.sigma_depth_m, source, "filter");
    readField(f, "edge_jump_per_m", p.filter.edge_jump_per_m, source, "filter");
    readField(f, "edge_keep_near", p.filter.edge_keep_near, source, "filter");
    readField(f, "edge_near_min_gap", p.filter.edge_near_min_gap, source, "filter");
    readField(f, "edge_near_weight", p.filter.edge_near_weight, source, "filter");
  }
  if (j.contains("fill")) {
    const auto& f = j["fill"];
    readField(f, "max_hole_m", p.fill.max_hole_m, source, "fill");
    readField(f, "tolerance_m", p.fill.tolerance_m, source, "fill");
    readField(f, "max_incidence_deg", p.fill.max_incidence_deg, source, "fill");
    readField(f, "min_frames", p.fill.min_frames, source, "fill");
  }
  if (j.contains("icp")) {
    const auto& c = j["icp"];
    readField(c, "levels", p.icp.levels, source, "icp");
    if (c.contains("iterations")) {
      const auto& it = c["iterations"];
      if (!it.is_array() || it.size() != 3 || !it[0].is_number_integer() ||
          !it[1].is_number_integer() || !it[2].is_number_integer())
        throw InputError(source, "field 'icp.iterations' must be an array of 3 integers");
      for (int i = 0; i < 3; ++i)
        p.icp.iterations[i] = it[i].get<int>();
    }
    readField(c, "max_distance_m", p.icp.max_distance_m, source, "icp");
    readField(c, "max_normal_angle_deg", p.icp.max_normal_angle_deg, source, "icp");
    readField(c, "convergence_translation_m", p.icp.convergence_translation_m, source, "icp");
    readField(c, "convergence_rotation_rad", p.icp.convergence_rotation_rad, source, "icp");
    readField(c, "finest_stride", p.icp.finest_stride, source, "icp");
    readField(c, "huber_delta_m", p.icp.huber_delta_m, source, "icp");
    readField(c, "point_sigma_m", p.icp.point_sigma_m, source, "icp");
  }
  if (j.contains("loss")) {
    const auto& l = j["loss"];
    readField(l, "min_inlier_ratio", p.loss.min_inlier_ratio, source, "loss");
    readField(l, "max_rms_residual_m", p.loss.max_rms_residual_m, source, "loss");
    readField(l, "max_translation_jump_m", p.loss.max_translation_jump_m, source, "loss");
    readField(l, "max_rotation_jump_deg", p.loss.max_rotation_jump_deg, source, "loss");
    readField(l, "min_valid_fraction", p.loss.min_valid_fraction, source, "loss");
  }
  if (j.contains("pose")) {
    const auto& q = j["pose"];
    readField(q, "use_hardware", p.pose.use_hardware, source, "pose");
    readField(q, "prior_in_icp", p.pose.prior_in_icp, source, "pose");
    readField(q, "prior_sigma_rotation_deg", p.pose.prior_sigma_rotation_deg, source, "pose");
    readField(q, "prior_sigma_translation_m", p.pose.prior_sigma_translation_m, source, "pose");
    readField(q, "prior_sigma_scale", p.pose.prior_sigma_scale, source, "pose");
    readField(q, "absolute_prior_scale", p.pose.absolute_prior_scale, source, "pose");
    readField(q, "absolute_prior_tilt", p.pose.absolute_prior_tilt, source, "pose");
    readField(q, "camera_up_frames", p.pose.camera_up_frames, source, "pose");
    readField(q, "icp_weight", p.pose.icp_weight, source, "pose");
    readField(q, "hardware_weight", p.pose.hardware_weight, source, "pose");
    std::string mode = toString(p.pose.mode);
    readField(q, "mode", mode, source, "pose");
    if (mode == "absolute")
      p.pose.mode = BlendMode::Absolute;
    else if (mode == "relative")
      p.pose.mode = BlendMode::Relative;
    else
      throw InputError(
          source, "field 'pose.mode' must be \"absolute\" or \"relative\", not \"" + mode + "\"");
  }
  const std::string why = p.validate();
  if (!why.empty()) throw InputError(source, why);
  return p;
}

std::string FusionParams::validate() const {
  std::ostringstream why;
  const auto finitePositive = [](double x) { return std::isfinite(x) && x > 0; };
  if (volume.resolution < 8 || volume.resolution > 1024 || volume.resolution % 8 != 0)
    why << "volume.resolution " << volume.resolution << " must be a multiple of 8 in [8, 1024]";
  else if (!finitePositive(volume.voxel_size_m) || volume.voxel_size_m > 0.1)
    why << "volume.voxel_size_m " << volume.voxel_size_m << " must be in (0, 0.1] m";
  else if (!finitePositive(volume.truncation_m) || volume.truncation_m < 1.5 * volume.voxel_size_m)
    why << "volume.truncation_m " << volume.truncation_m << " must be at least 1.5 voxels ("
        << 1.5 * volume.voxel_size_m << " m)";
  else if (volume.max_weight < 1 || volume.max_weight > 65535)
    why << "volume.max_weight " << volume.max_weight << " must be in [1, 65535]";
  else if (filter.radius_px < 0 || filter.radius_px > 8)
    why << "filter.radius_px " << filter.radius_px << " must be in [0, 8]";
  else if (!finitePositive(filter.sigma_space_px) || !finitePositive(filter.sigma_depth_m))
    why << "filter sigmas must be finite and positive";
  else if (!(filter.edge_jump_per_m >= 0) || !std::isfinite(filter.edge_jump_per_m))
    why << "filter.edge_jump_per_m must be finite and >= 0";
  else if (!(filter.edge_keep_near >= 0) || !std::isfinite(filter.edge_keep_near))
    why << "filter.edge_keep_near must be finite and >= 0";
  else if (!(filter.edge_near_min_gap >= 0) || !std::isfinite(filter.edge_near_min_gap))
    why << "filter.edge_near_min_gap must be finite and >= 0";
  else if (!(filter.edge_near_weight > 0 && filter.edge_near_weight <= 1))
    why << "filter.edge_near_weight must be in (0, 1]";
  else if (icp.levels < 1 || icp.levels > 3)
    why << "icp.levels " << icp.levels << " must be 1, 2 or 3";
  else if (icp.iterations[0] < 0 || icp.iterations[1] < 0 || icp.iterations[2] < 0 ||
           icp.iterations[0] > 100 || icp.iterations[1] > 100 || icp.iterations[2] > 100)
    why << "icp.iterations must be in [0, 100]";
  else if (!finitePositive(icp.max_distance_m) || !finitePositive(icp.max_normal_angle_deg) ||
           icp.max_normal_angle_deg >= 90)
    why << "icp.max_distance_m must be positive and icp.max_normal_angle_deg in (0, 90)";
  else if (icp.finest_stride < 1 || icp.finest_stride > 8)
    why << "icp.finest_stride " << icp.finest_stride << " must be in [1, 8]";
  else if (!(icp.huber_delta_m >= 0) || !std::isfinite(icp.huber_delta_m) ||
           !finitePositive(icp.point_sigma_m))
    why << "icp.huber_delta_m must be >= 0 and icp.point_sigma_m positive";
  else if (!finitePositive(pose.prior_sigma_rotation_deg) ||
           !finitePositive(pose.prior_sigma_translation_m))
    why << "pose.prior_sigma_rotation_deg and pose.prior_sigma_translation_m must be positive";
  else if (!(pose.prior_sigma_scale >= 0) || !std::isfinite(pose.prior_sigma_scale))
    why << "pose.prior_sigma_scale " << pose.prior_sigma_scale << " must be finite and >= 0";
  else if (!(pose.absolute_prior_scale >= 0) || !std::isfinite(pose.absolute_prior_scale))
    why << "pose.absolute_prior_scale " << pose.absolute_prior_scale << " must be finite and >= 0";
  else if (pose.camera_up_frames < 0 || pose.camera_up_frames > 10000)
    why << "pose.camera_up_frames " << pose.camera_up_frames << " must be in [0, 10000]";
  else if (!(loss.min_inlier_ratio >= 0 && loss.min_inlier_ratio <= 1) ||
           !(loss.min_valid_fraction >= 0 && loss.min_valid_fraction <= 1))
    why << "loss ratios must be in [0, 1]";
  else if (!finitePositive(loss.max_rms_residual_m) ||
           !finitePositive(loss.max_translation_jump_m) ||
           !finitePositive(loss.max_rotation_jump_deg))
    why << "loss thresholds must be finite and positive";
  else if (!(pose.icp_weight >= 0) || !(pose.hardware_weight >= 0) ||
           !(pose.icp_weight + pose.hardware_weight > 0) || !std::isfinite(pose.icp_weight) ||
           !std::isfinite(pose.hardware_weight))
    why << "pose weights (" << pose.icp_weight << ", " << pose.hardware_weight
        << ") must be non-negative with a positive sum";
  else if (!(fill.max_hole_m >= 0 && fill.max_hole_m <= 1))
    why << "fill.max_hole_m " << fill.max_hole_m << " must be in [0, 1] m";
  else if (!finitePositive(fill.tolerance_m) || fill.tolerance_m > 0.1)
    why << "fill.tolerance_m " << fill.tolerance_m << " must be in (0, 0.1] m";
  else if (!(fill.max_incidence_deg > 0 && fill.max_incidence_deg <= 90))
    why << "fill.max_incidence_deg " << fill.max_incidence_deg << " must be in (0, 90]";
  else if (fill.min_frames < 1 || fill.min_frames > 100000)
    why << "fill.min_frames " << fill.min_frames << " must be in [1, 100000]";
  return why.str();
}

}  // namespace headscan::fusion
