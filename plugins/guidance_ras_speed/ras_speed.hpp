// GuidanceLaw `ras_speed`: the speed laws SPDCTR / SPDREC / SPDOFC of Uhrin (1976) as the
// speed command of the controlled (receiving) ship B, from its longitudinal position ADX
// relative to the reference (supply) ship A. Writes Commands::speed (units of u1). See
// README.md beside this file.
#pragma once
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "helmsman/model.hpp"
#include "helmsman/plugin.hpp"
#include "speed_laws.hpp"

namespace helmsman::ras_speed {

enum class Law { kSpdctr, kSpdrec, kSpdofc };
enum class AdxSource {
  kTrans,   // TRANS of the true positions in the reference ship's heading axes (digest 8.1)
  kSensor,  // -DA*cos(AA1) from the controlled ship's range/bearing channels (RBMEAS)
};

struct RasSpeedParams {
  CommandPort speed{"speed", "u1"};  // the command it writes (`command:`)
  Law law = Law::kSpdrec;
  std::size_t reference = 0;                             // vessel index of ship A
  std::size_t controlled = 1;                            // vessel index of ship B (from the BuildContext)
  double spd01 = 1.0;                                    // SPD01: reference speed, u1
  double spd02 = 1.5;                                    // SPD02: approach speed, u1
  double sw = std::numeric_limits<double>::quiet_NaN();  // SW (NaN for spdctr)
  bool sw_from_swcl = false;
  double dead_zone = kDeadZoneL;  // L
  UpperBranch upper = UpperBranch::kSymmetric;
  double xofsd = 0.0;              // XOFSD, L (spdofc only)
  double xofs_initial = 0.0;       // XOFS before the switch (the DSL's PARAM XOFS=0.0)
  double offset_switch_s = 450.0;  // ATIME after which XOFS = XOFSD, s
  double time_scale_s = 20.84765;  // LUC, s per unit T (ATIME = LUC*TIME)
  AdxSource adx_source = AdxSource::kTrans;
  std::string sensor = "range_bearing";  // sensor id whose channels R1, R2, BB1, BB2 are read
  bool per_stage = true;                 // evaluate the law at every integrator stage (DSL DERIVATIVE)
};

// Per-run memory: what the last Update() left.
struct RasSpeedMemory : RunMemory {
  bool updated = false;
  double xofs = 0;  // the offset in force (set once per sample)
  double adx = std::numeric_limits<double>::quiet_NaN();
  double speed_cmd = std::numeric_limits<double>::quiet_NaN();
};

class RasSpeed : public GuidanceLaw {
 public:
  explicit RasSpeed(RasSpeedParams p) : p_(std::move(p)) {}
  std::vector<ChannelSpec> CommandsWritten() const override { return {p_.speed.Spec()}; }
  void Connect(const ChannelMap& m) override { p_.speed.Connect(m); }

  std::unique_ptr<RunMemory> AllocateMemory() const override;
  void Update(const GuidanceContext& c, RunMemory* m, Commands& out) const override;
  // Update(): ADX from the positions and A's heading, or from the measurements.
  bool ReadsStatesOnly() const override { return true; }
  bool HasContinuousPart() const override { return p_.per_stage; }
  void EvaluateContinuous(const GuidanceContext& c, const RunMemory* m, Commands& out) const override;
  Columns RecordColumns() const override { return {{"ADX", "XOFS", "SW", "speed_cmd"}}; }
  void Record(const RunMemory* m, double* out) const override;

  // ADX (L, + when the controlled ship is ahead) as the configured source sees it.
  double Adx(const GuidanceContext& c) const;
  // The law's speed command (u1) for a given ADX and XOFS.
  double Command(double adx, double xofs) const;
  // The offset in force after a sample at time T (DSL: IF (ATIME.GT.450.0) XOFS=XOFSD).
  double OffsetAt(double T, double previous) const;
  const RasSpeedParams& params() const { return p_; }

 private:
  RasSpeedParams p_;
};

// Factory (the plugin registers it as GuidanceLaw `ras_speed`).
std::unique_ptr<GuidanceLaw> MakeRasSpeed(const ConfigNode& c, const BuildContext& ctx);

}  // namespace helmsman::ras_speed
