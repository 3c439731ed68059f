// GuidanceLaw `hdgras_autopilot`: the RAS heading control of Uhrin (1976) for the receiving
// (control) ship B, from its own range_bearing sensor, its own heading and yaw rate only.
//
//   Update()              once per sample (the DSL DYNAMIC segment, seed lines 6781-6783,
//                         7496-7499): AA1 = (BB1+BB2)/2, DA, CALL SWTCH/SWTCHF -> the gains
//                         for the next step; IF (ATIME.GT.450.0) XOFS = XOFSD.
//   EvaluateContinuous()  every integrator stage (the DSL DERIVATIVE NOSORT block, seed lines
//                         6506-6519): HDGRAS -> PSIDES, autopilot -> rudder command (deg).
//   evaluate: per_sample  the HDGRAS + autopilot part runs in Update() too and its rudder
//                         command is held until the next sample (zero-order hold).
// Kernels: hdgras.hpp. Decisions: README.md.
#include <algorithm>
#include <string>
#include <vector>

#include "hdgras.hpp"
#include "helmsman/config.hpp"
#include "helmsman/plugin.hpp"

namespace helmsman::ras {

// Per-run memory. The schedule part is written by Update() only. The `mutable` fields are
// a per-run cache (channel indices) and the diagnostics of the last evaluation, written by
// EvaluateContinuous() through its const pointer; every run has its own memory.
struct RasMemory : RunMemory {
  // Tunable per-run copies of the parameters (initialised from the loaded Params; see
  // Tunables()): the gain sets, the fixed gains and DD.
  ScheduleParams sp;
  Gains fixed;
  double DD = 0.2;
  ScheduleState sched;
  double XOFS = 0;
  double AMDX = 0, AMDY = 0;
  mutable bool resolved = false;
  mutable std::size_t idx[6] = {0, 0, 0, 0, 0, 0};
  mutable double PSIADC = 0, PSIDIF = 0, PSIDED = 0, DA = 0, AA1 = 0, DDUMB = 0, rudder_cmd = 0;
};

class HdgrasAutopilot : public GuidanceLaw {
 public:
  struct Params {
    std::string id, where;  // for messages
    std::string sensor = "range_bearing";
    int IS = 1;
    double DD = 0.2, RD = 1.0;
    enum { kFixed, kSwtch, kSwtchf } schedule = kSwtch;
    GainSet fixed_set = kApproach;
    Gains fixed;  // schedule fixed
    ScheduleParams sp;
    int initial_N = 1;
    double XOFS0 = 0, XOFSD = 0, offset_switch_s = 450.0, time_scale_s = 20.84765;
    double rudder_limit_deg = 30.0;
    ArcsinGuard guard = ArcsinGuard::kClamp;
    double shrink_factor = 0.99;
    bool circular_mean = false;
    bool per_stage = true;
    CommandPort rudder{"rudder_deg", "deg"};  // the command it writes (`command:`)
  };
  std::vector<ChannelSpec> CommandsWritten() const override { return {p_.rudder.Spec()}; }
  void Connect(const ChannelMap& m) override { p_.rudder.Connect(m); }
  explicit HdgrasAutopilot(Params p) : p_(std::move(p)) {
    for (const char* ch : {"R1", "B1", "BB1", "R2", "B2", "BB2"})
      channel_names_.push_back(p_.sensor + "." + ch);
  }

  std::unique_ptr<RunMemory> AllocateMemory() const override {
    auto m = std::make_unique<RasMemory>();
    m->sp = p_.sp;
    m->fixed = p_.fixed;
    m->DD = p_.DD;
    m->sched.N = p_.initial_N;
    InitialGains(*m);
    m->XOFS = p_.XOFS0;
    return m;
  }

  // Tunables: DD and the four gains of each set the configuration uses. With schedule
  // `fixed`, "gains.fixed.<G>" and "gains.<fixed_set>.<G>" are the same value (the one
  // active set); with swtch/swtchf, the approach, settling and turn sets. Setting a gain of
  // a set leaves the other sets as loaded (a settling set derived from the approach set is
  // not re-derived).
  std::vector<std::string> Tunables() const override {
    std::vector<std::string> t{"DD"};
    std::vector<std::string> sets;
    if (p_.schedule == Params::kFixed)
      sets = {"fixed", SetName(p_.fixed_set)};
    else
      sets = {"approach", "settling", "turn"};
    for (const auto& s : sets)
      for (const char* g : {"RSENS", "WTSENS", "RGN", "VFBG"}) t.push_back("gains." + s + "." + g);
    return t;
  }
  bool SetTunable(RunMemory* mem, const std::string& name, double v) const override {
    auto* m = static_cast<RasMemory*>(mem);
    if (name == "DD") {
      m->DD = v;
      return true;
    }
    const std::string pre = "gains.";
    if (name.compare(0, pre.size(), pre) != 0) return false;
    const std::size_t dot = name.find('.', pre.size());
    if (dot == std::string::npos) return false;
    const std::string set = name.substr(pre.size(), dot - pre.size()), g = name.substr(dot + 1);
    Gains* target = nullptr;
    if (p_.schedule == Params::kFixed) {
      if (set == "fixed" || set == SetName(p_.fixed_set)) target = &m->fixed;
    } else {
      target = set == "approach"   ? &m->sp.approach
               : set == "settling" ? &m->sp.settling
               : set == "turn"     ? &m->sp.turn
                                   : nullptr;
    }
    if (!target) return false;
    double* field = g == "RSENS"    ? &target->RSENS
                    : g == "WTSENS" ? &target->WTSENS
                    : g == "RGN"    ? &target->RGN
                    : g == "VFBG"   ? &target->VFBG
                                    : nullptr;
    if (!field) return false;
    *field = v;
    InitialGains(*m);  // the gains before the first Update() follow the tuned set
    return true;
  }

  // DSL DYNAMIC: AA1, DA from the current measurements, SWTCH/SWTCHF, XOFS switch.
  void Update(const GuidanceContext& c, RunMemory* mem, Commands& out) const override {
    auto* m = static_cast<RasMemory*>(mem);
    const Measurements meas = Read(c, *m);
    const Kinematics& own = c.world.vessels.at(c.controlled).kin;
    const double DA = (meas.R1 + meas.R2) / 2.0;
    const double AA1 = CentreBearing(meas.BB1, meas.BB2, p_.circular_mean);  // AA1=(BB1+BB2)/2.0
    const double BDOT2D = Degrad01(own.r);
    if (p_.schedule == Params::kFixed) {
      // Program #5: no schedule; AMDX/AMDY are still computed for the record.
      double DDC = p_.IS == 0 ? -m->DD : m->DD;
      m->AMDY = DDC + DA * std::sin(AA1);
      m->AMDX = DA * std::cos(AA1);
    } else {
      const ScheduleOutput so = Schedule(m->sp, m->DD, DA, AA1, p_.IS, BDOT2D, m->XOFS, m->sched);
      m->AMDX = so.AMDX;
      m->AMDY = so.AMDY;
      if (p_.schedule == Params::kSwtchf && c.T * p_.time_scale_s > p_.offset_switch_s)
        m->XOFS = p_.XOFSD;  // IF (ATIME.GT.450.0) XOFS=XOFSD, after the call: next step
    }
    // The command at this instant with the new gains: held in per_sample mode; in per_stage
    // mode the continuous part overwrites it at every stage (kept for the held command).
    out[p_.rudder.slot] = Steer(c, meas, *m);
  }

  // Update(): the measurements, own heading and own yaw rate (no speed, command or signal).
  bool ReadsStatesOnly() const override { return true; }
  bool HasContinuousPart() const override { return p_.per_stage; }

  // DSL DERIVATIVE NOSORT: HDGRAS and the autopilot with the gains of the last Update().
  void EvaluateContinuous(const GuidanceContext& c, const RunMemory* mem, Commands& out) const override {
    const auto* m = static_cast<const RasMemory*>(mem);
    out[p_.rudder.slot] = Steer(c, Read(c, *m), *m);
  }

  Columns RecordColumns() const override {
    return {{"PSIADC", "PSIDIF", "PSIDES_deg", "DA", "AA1_deg", "AMDX", "AMDY", "gain_set", "N", "RSENS",
             "WTSENS", "RGN", "VFBG", "rudder_cmd_deg", "XOFS", "DDUMB_deg"}};
  }
  void Record(const RunMemory* mem, double* out) const override {
    const auto* m = static_cast<const RasMemory*>(mem);
    const Gains& g = m->sched.gains;
    const double v[] = {m->PSIADC,
                        m->PSIDIF,
                        m->PSIDED,
                        m->DA,
                        m->AA1 * kRadToDeg,
                        m->AMDX,
                        m->AMDY,
                        static_cast<double>(m->sched.set),
                        static_cast<double>(m->sched.N),
                        g.RSENS,
                        g.WTSENS,
                        g.RGN,
                        g.VFBG,
                        m->rudder_cmd,
                        m->XOFS,
                        m->DDUMB};
    for (std::size_t i = 0; i < sizeof(v) / sizeof(v[0]); ++i) out[i] = v[i];
  }

  const Params& params() const { return p_; }

 private:
  // HDGRAS + autopilot from the measurements, own heading and own yaw rate.
  double Steer(const GuidanceContext& c, const Measurements& meas, const RasMemory& m) const {
    const Kinematics& own = c.world.vessels.at(c.controlled).kin;
    const Gains& g = m.sched.gains;
    HdgrasInput in;
    in.m = meas;
    in.IS = p_.IS;
    in.DD = m.DD;
    in.RD = p_.RD;
    in.RSENS = g.RSENS;
    in.WTSENS = g.WTSENS;
    in.PSIB = own.psi;  // YAW2: the 10th argument of HDGRAS
    in.circular_mean = p_.circular_mean;
    in.guard = p_.guard;
    in.shrink_factor = p_.shrink_factor;
    const HdgrasOutput h = Hdgras(in);
    const AutopilotOutput a = Autopilot(own.psi, own.r, h.PSIDED, g.VFBG, g.RGN, p_.rudder_limit_deg);
    m.PSIADC = h.PSIADC;
    m.PSIDIF = h.PSIDIF;
    m.PSIDED = h.PSIDED;
    m.DA = h.DA;
    m.AA1 = h.AA1;
    m.DDUMB = a.DDUMB;
    m.rudder_cmd = a.DLTS;
    return a.DLTS;
  }

  Measurements Read(const GuidanceContext& c, const RasMemory& m) const {
    if (!m.resolved) {
      for (std::size_t k = 0; k < 6; ++k) {
        std::size_t i = 0;
        while (i < c.channels.size() && c.channels[i] != channel_names_[k]) ++i;
        if (i == c.channels.size()) {
          std::string known;
          for (const auto& ch : c.channels) known += (known.empty() ? "" : ", ") + ch;
          throw ConfigError(p_.where + ": error: guidance '" + p_.id + "': vessel '" +
                            c.world.names.at(c.controlled) + "' has no sensor channel '" + channel_names_[k] +
                            "'; give the vessel a range_bearing sensor with id '" + p_.sensor +
                            "' or set 'sensor:' to its id (channels: " +
                            (known.empty() ? std::string("none") : known) + ")");
        }
        m.idx[k] = i;
      }
      m.resolved = true;
    }
    const auto& v = c.measurements;
    return Measurements{v[m.idx[0]], v[m.idx[1]], v[m.idx[2]], v[m.idx[3]], v[m.idx[4]], v[m.idx[5]]};
  }

  static std::string SetName(GainSet s) {
    return s == kApproach ? "approach" : s == kSettling ? "settling" : "turn";
  }
  void InitialGains(RasMemory& m) const {
    if (p_.schedule == Params::kFixed) {
      m.sched.set = p_.fixed_set;
      m.sched.gains = m.fixed;
    } else {
      m.sched.set = kApproach;  // program #6: PARAM RSENS... = the approach set
      m.sched.gains = m.sp.approach;
    }
  }

  Params p_;
  std::vector<std::string> channel_names_;
};

// ---------------------------------------------------------------------------------------
// Factory

namespace {

Gains ReadGains(const ConfigNode& n, const Gains& d) {
  Gains g;
  g.RSENS = n.Number("RSENS", d.RSENS, -1e6, 1e6);
  g.WTSENS = n.Number("WTSENS", d.WTSENS, -1e6, 1e6);
  g.RGN = n.Number("RGN", d.RGN, -1e6, 1e6);
  g.VFBG = n.Number("VFBG", d.VFBG, -1e6, 1e6);
  return g;
}

GainSet SetOf(const std::string& s) {
  return s == "approach" ? kApproach : s == "settling" ? kSettling : kTurn;
}

}  // namespace

std::unique_ptr<GuidanceLaw> MakeHdgrasAutopilot(const ConfigNode& c, const BuildContext& ctx) {
  using P = HdgrasAutopilot::Params;
  P p;
  p.id = c.Optional<std::string>("id", "hdgras_autopilot");
  p.where = c.Where();
  p.sensor = c.Optional<std::string>("sensor", "range_bearing");
  // The six channels Read() looks up must exist on the vessel: a configuration error at load
  // (at 'sensor:' when given), not at the first sample.
  if (ctx.sensor_channels) {
    const auto& have = *ctx.sensor_channels;
    for (const char* ch : {"R1", "B1", "BB1", "R2", "B2", "BB2"}) {
      const std::string name = p.sensor + "." + ch;
      if (std::find(have.begin(), have.end(), name) != have.end()) continue;
      std::string known;
      for (const auto& k : have) known += (known.empty() ? "" : ", ") + k;
      const ConfigNode at = c.Has("sensor") ? c.Child("sensor") : c;
      at.Fail("vessel '" + ctx.vessel + "' has no sensor channel '" + name + "'",
              "give the vessel a range_bearing sensor with id '" + p.sensor +
                  "' or set 'sensor:' to its id (channels: " + (known.empty() ? std::string("none") : known) +
                  ")");
    }
  }
  p.time_scale_s = ctx.time_scale_s;
  // side IS: 1 port side to (B on A's starboard side, the baseline), 0 starboard side to
  if (c.Has("side")) {
    p.IS = c.Child("side").As<int>();
    if (p.IS != 0 && p.IS != 1) c.Child("side").Fail("must be 1 (port side to) or 0 (starboard side to)", "");
  }
  p.DD = c.Number("DD", 0.2, -10.0, 10.0);
  // RD: the spacing of the reflectors on the reference ship; the thesis passes the same
  // RD = 1.0 to RBMEAS and HDGRAS (seed 6629, 3191-3194). Default: the own hull's frames.
  if (c.Has("RD")) {
    p.RD = c.Number("RD", 1e-9, 100.0);
  } else {
    const HullGeometry* g = ctx.hull ? &ctx.hull->geometry() : nullptr;
    const bool ok = g && g->frames.count("fore_sensor") && g->frames.count("aft_sensor") &&
                    g->length_ft > 0 && g->FrameSpacingL("fore_sensor", "aft_sensor") > 0;
    if (!ok)
      c.Fail("the hull of vessel '" + ctx.vessel + "' has no distinct 'fore_sensor'/'aft_sensor' frames",
             "give RD (the reflector spacing on the reference ship, L)");
    p.RD = g->FrameSpacingL("fore_sensor", "aft_sensor");
  }
  const std::string sched = c.Choice("schedule", {"fixed", "swtch", "swtchf"}, "swtch");
  p.schedule = sched == "fixed" ? P::kFixed : sched == "swtch" ? P::kSwtch : P::kSwtchf;
  const bool scheduled = p.schedule != P::kFixed;
  // A key that would be silently ignored in this configuration is an error.
  auto only_if = [&](bool ok, const std::string& key, const std::string& setting, const std::string& why) {
    if (!ok && c.Has(key)) c.Child(key).Fail("has no effect with " + setting, why);
  };
  const std::string with_sched = "schedule '" + sched + "'";

  // gains: {approach, settling, turn, fixed}
  ConfigNode gn = c.OptionalChild("gains");
  ScheduleParams& sp = p.sp;
  sp.final_form = p.schedule == P::kSwtchf;
  sp.approach = ReadGains(gn.OptionalChild("approach"), Gains{1.86642, 2.38692, 23.41847, 4.35162});
  // settling = the approach set with RSENS raised to 4.0 (seed 989, 5267-5270)
  Gains sd = sp.approach;
  sd.RSENS = 4.0;
  sp.settling = ReadGains(gn.OptionalChild("settling"), sd);
  sp.turn =
      ReadGains(gn.OptionalChild("turn"), Gains{1.99765, 0.7357, 49.97757, sp.final_form ? 0.1 : 0.084028});
  // schedule fixed: one gain set, optionally overridden key by key under gains.fixed
  only_if(!scheduled, "fixed_set", with_sched, "use it with schedule: fixed");
  p.fixed_set = SetOf(c.Choice("fixed_set", {"approach", "settling", "turn"}, "approach"));
  const Gains& base = p.fixed_set == kApproach   ? sp.approach
                      : p.fixed_set == kSettling ? sp.settling
                                                 : sp.turn;
  if (!scheduled) {
    p.fixed = ReadGains(gn.OptionalChild("fixed"), base);
  } else if (gn.Has("fixed")) {
    gn.Child("fixed").Fail("has no effect with schedule '" + sched + "'",
                           "use gains.fixed with schedule: fixed");
  }

  // schedule thresholds
  for (const char* k : {"station_dy", "settling_dy", "alongside_dx", "reset_dx", "latch_count",
                        "damping_rate_threshold", "damping_rate_units", "damping_vfbg", "initial_N"})
    only_if(scheduled, k, with_sched, "the thresholds belong to schedules swtch/swtchf");
  sp.station_dy = c.Number("station_dy", 0.005, 0.0, 100.0);
  sp.settling_dy = c.Number("settling_dy", 0.05, 0.0, 100.0);
  sp.alongside_dx = c.Number("alongside_dx", 0.5, 0.0, 100.0);
  sp.reset_dx = c.Number("reset_dx", 1.0, 0.0, 100.0);
  sp.latch_count = c.Optional<int>("latch_count", 150);
  if (sp.latch_count < 1) c.Child("latch_count").Fail("must be >= 1", "");
  sp.damping_rate = c.Number("damping_rate_threshold", 2.0, 0.0, 1e6);
  const std::string units = c.Choice("damping_rate_units", {"deg_per_T", "deg_per_s"}, "deg_per_T");
  sp.rate_scale = units == "deg_per_T" ? 1.0 : 1.0 / ctx.time_scale_s;
  sp.damping_vfbg = c.Number("damping_vfbg", 1.0, -1e6, 1e6);
  p.initial_N = c.Optional<int>("initial_N", 1);

  // longitudinal offset (SWTCHF only)
  const bool final_form = p.schedule == P::kSwtchf;
  for (const char* k : {"XOFS", "XOFSD", "offset_switch_s", "xofs_form"})
    only_if(final_form, k, with_sched, "the offset XOFS belongs to schedule swtchf");
  p.XOFS0 = c.Number("XOFS", 0.0, -100.0, 100.0);
  p.XOFSD = c.Number("XOFSD", 0.0, -100.0, 100.0);
  p.offset_switch_s = c.Number("offset_switch_s", 450.0, -1e12, 1e12);
  sp.xofs_consistent = c.Choice("xofs_form", {"literal", "consistent"}, "literal") == "consistent";

  p.rudder_limit_deg = c.Number("rudder_limit_deg", 30.0, 0.0, 90.0);
  const std::string guard = c.Choice("arcsin_guard", {"clamp", "shrink"}, "clamp");
  p.guard = guard == "clamp" ? ArcsinGuard::kClamp : ArcsinGuard::kShrink;
  only_if(guard == "shrink", "arcsin_shrink_factor", "arcsin_guard '" + guard + "'",
          "use it with arcsin_guard: shrink");
  p.shrink_factor = c.Number("arcsin_shrink_factor", 0.99, 1e-6, 1.0 - 1e-12);
  p.circular_mean = c.Choice("mean_bearing", {"arithmetic", "circular"}, "arithmetic") == "circular";
  p.per_stage = c.Choice("evaluate", {"per_stage", "per_sample"}, "per_stage") == "per_stage";
  p.rudder.name = c.Optional<std::string>("command", p.rudder.name);
  return std::make_unique<HdgrasAutopilot>(p);
}

void Register(Registry& r) {
  r.Add<GuidanceLaw>("hdgras_autopilot", &MakeHdgrasAutopilot,
                     "RAS heading control: HDGRAS desired heading + autopilot, SWTCH/SWTCHF gain schedule");
}

}  // namespace helmsman::ras

HELMSMAN_PLUGIN("guidance_ras_heading", "1.0.0", helmsman::ras::Register)
