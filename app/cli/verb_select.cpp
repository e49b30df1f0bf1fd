// headscan select MESH --session S --mode table|seated --out M: cuts the head
// or bust out of a reconstruction (the paper's Algorithms 1 and 2) and writes
// it z-up in the support plane's frame; the selection and its parameters go
// into the session so that a review can re-apply (--reuse) or undo (--undo)
// an edit. The work is engine/selection.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "app/cli/verb.h"
#include "engine/core/error.h"
#include "engine/io/mesh_io.h"
#include "engine/selection/selection.h"
#include "engine/session/session.h"

namespace headscan::cli {

namespace {

const std::map<int, Pose>& sessionPoseMap(const Session& s, const std::string& which) {
  const std::map<int, Pose>* m = nullptr;
  if (which == "estimated" || (which == "auto" && !s.estimatedPoses().empty()))
    m = &s.estimatedPoses();
  else if (which == "ground-truth" || which == "auto")
    m = &s.groundTruthPoses();
  else
    throw InputError(std::string("--poses"),
                     "'" + which + "' is not auto, estimated or ground-truth");
  if (m->empty())
    throw InputError(s.directory(),
                     "no " + std::string(which == "auto" ? "estimated or ground-truth" : which) +
                         " camera poses (run `headscan reconstruct` first)");
  return *m;
}

std::vector<Pose> sessionPoses(const Session& s, const std::string& which) {
  std::vector<Pose> out;
  for (const auto& [i, p] : sessionPoseMap(s, which))
    out.push_back(p);
  return out;
}

class SelectVerb : public Verb {
 public:
  std::string name() const override { return "select"; }
  std::string summary() const override {
    return "Cut the head or bust out of a reconstruction (table: RANSAC plane + prism; seated: "
           "crown "
           "plane - offset_head)";
  }
  void configure(CLI::App& command) override {
    command.add_option("MESH", mesh_, "Reconstructed mesh (world frame of the session)")
        ->required();
    command.add_option("--session", session_, "Session whose camera poses bound the selection")
        ->required();
    command.add_option("--mode", mode_, "table (a head on a table) or seated (a person)")
        ->default_val("table");
    command.add_option("--out", out_, "Mesh to write: the subject, z up, support plane at z = 0")
        ->required();
    command.add_option("--offset-head", offset_,
                       "Seated: depth of the bust below the crown, metres (default 0.30)");
    command.add_option("--params", params_,
                       "JSON file of SelectionParams fields (see docs/print.md)");
    command.add_option("--poses", poses_, "auto, estimated or ground-truth")->default_val("auto");
    command
        .add_option("--frame-points", framePoints_,
                    "Table: depth frames of the session, spread over the loop, whose points "
                    "join the mesh's for the table search (0: the mesh alone)")
        ->default_val(8);
    command.add_flag("--reuse", reuse_,
                     "Re-apply the selection stored in the session (after an edit)");
    command.add_flag("--undo", undo_, "Go back to the previous selection stored in the session");
    command.add_flag("--world", world_,
                     "Write the subject in the world frame instead of the plane frame");
  }

  int run(Console& console) override {
    if (reuse_ && undo_) throw InputError(std::string("--undo"), "use either --reuse or --undo");
    const Session session = Session::open(session_);
    SelectionParams params;
    if (!params_.empty()) {
      std::ifstream in(params_);
      if (!in) throw InputError(params_, "cannot read the parameters file");
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(in);
      } catch (const nlohmann::json::exception& e) {
        throw InputError(params_, std::string("malformed JSON: ") + e.what());
      }
      params = SelectionParams::fromJson(j, params_);
    }
    if (offset_ > 0) params.offset_head_m = offset_;
    if (const std::string why = params.validate(); !why.empty())
      throw InputError(std::string("--offset-head"), why);
    const SelectionMode mode = selectionModeFromString(mode_);
    const TriangleMesh mesh = readMesh(mesh_);
    const nlohmann::json previous = session.manifest().stages.contains("select")
                                        ? session.manifest().stages["select"]
                                        : nlohmann::json(nullptr);
    const std::string source = (std::filesystem::path(session_) / "manifest.json").string();

    Selection sel;
    nlohmann::json base = previous;
    if (reuse_ || undo_) {
      if (!previous.is_object() || !previous.contains("selection"))
        throw InputError(source,
                         "no stored selection to " + std::string(reuse_ ? "re-apply" : "undo"));
      if (previous.contains("params"))
        params = SelectionParams::fromJson(previous["params"], source + " stages.select.params");
      if (undo_) {
        if (!previous.contains("history") || !previous["history"].is_array() ||
            previous["history"].empty())
          throw InputError(source, "no earlier selection to go back to");
        auto history = previous["history"];
        sel = Selection::fromJson(history.back(), source + " stages.select.history");
        history.erase(history.size() - 1);
        base = {{"history", history}};  // the undone selection is dropped, not pushed
      } else {
        sel = Selection::fromJson(previous["selection"], source + " stages.select.selection");
        base = {{"history", previous.value("history", nlohmann::json::array())}};
      }
    } else {
      if (framePoints_ < 0) throw InputError(std::string("--frame-points"), "must not be negative");
      std::vector<Vec3f> frame_points;
      if (mode == SelectionMode::Table && framePoints_ > 0)
        frame_points = sessionFramePoints(session, sessionPoseMap(session, poses_), framePoints_);
      sel = selectOnMesh(mesh, sessionPoses(session, poses_), mode, params, Progress(&console),
                         frame_points);
    }
    CropReport rep;
    const TriangleMesh out = cropMesh(mesh, sel, params, !world_, &rep);
    console.finishProgress();
    MeshWriteOptions w;
    w.comment = "headscan select (" + toString(sel.mode) + ")";
    writeMesh(out_, out, w);
    const nlohmann::json result = {{"mesh", std::filesystem::absolute(out_).string()},
                                   {"faces", rep.faces_kept},
                                   {"faces_in_prism", rep.faces_in_prism},
                                   {"components_in_prism", rep.components_in_prism},
                                   {"fragments_kept", rep.fragments_kept},
                                   {"area_m2", rep.area_kept},
                                   {"frame", world_ ? "world" : "plane"}};
    bool recorded = false;
    if (!session.isTum()) {
      writeStageRecord(session_, "select", makeSelectionRecord(params, sel, result, base));
      recorded = true;
    } else {
      console.warn("a TUM sequence has no manifest: the selection is not recorded");
    }
    nlohmann::json r = result;
    r["selection"] = sel.toJson();
    r["recorded_in_session"] = recorded;
    console.result(r);
    char line[256];
    std::snprintf(line, sizeof line,
                  "selected %zu faces (%.3f m^2, %zu pieces in the prism) with the %s %s into %s",
                  rep.faces_kept, rep.area_kept, rep.components_in_prism,
                  toString(sel.mode).c_str(),
                  sel.mode == SelectionMode::Table ? "plane" : "crown plane", out_.c_str());
    console.text(line);
    return 0;
  }

 private:
  std::string mesh_, session_, mode_, out_, params_, poses_;
  int framePoints_ = 8;
  double offset_ = -1;
  bool reuse_ = false, undo_ = false, world_ = false;
};

}  // namespace

HEADSCAN_REGISTER_VERB(SelectVerb);

}  // namespace headscan::cli
