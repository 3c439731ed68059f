// GuidanceLaw `ras_speed` (Uhrin 1976, ch. III.B; Programs #5-#10). See ras_speed.hpp and
// README.md beside this file.
#include "ras_speed.hpp"

#include <cmath>
#include <sstream>

#include "helmsman/config.hpp"
#include "helmsman/errors.hpp"

namespace helmsman::ras_speed {

std::unique_ptr<RunMemory> RasSpeed::AllocateMemory() const {
  auto m = std::make_unique<RasSpeedMemory>();
  m->xofs = p_.xofs_initial;
  return m;
}

namespace {

std::size_t ChannelIndex(const GuidanceContext& c, const std::string& name, const std::string& sensor) {
  for (std::size_t i = 0; i < c.channels.size(); ++i)
    if (c.channels[i] == name) return i;
  std::string known;
  for (const auto& ch : c.channels) known += (known.empty() ? "" : ", ") + ch;
  throw ConfigError("guidance ras_speed (vessel '" + c.world.names[c.controlled] +
                    "'): adx_source sensor needs the channel '" + name + "' (sensor id '" + sensor +
                    "', channels R1, R2, BB1, BB2 as RBMEAS names them); the vessel's channels are: " +
                    (known.empty() ? "(none)" : known));
}

}  // namespace

double RasSpeed::Adx(const GuidanceContext& c) const {
  if (p_.adx_source == AdxSource::kTrans) {
    // TRANS(YAW1, DX, DY, ADX, ADY), RECONSTRUCTED (digest 8.1): B relative to A in A's axes.
    const Kinematics& a = c.world.vessels[p_.reference].kin;
    const Kinematics& b = c.world.vessels[c.controlled].kin;
    const double dx = b.x - a.x, dy = b.y - a.y;
    return dx * std::cos(a.psi) + dy * std::sin(a.psi);
  }
  // Own sensors (RBMEAS, digest 1): DA = (R1+R2)/2, AA1 = (BB1+BB2)/2 (the DSL's
  // AA1=(BB1+BB2)/2.0, seed line 7497); DA*cos(AA1) is SWTCH's AMDX, the distance of A's
  // centre ahead of B along B's heading, so ADX = -DA*cos(AA1).
  const std::string& s = p_.sensor;
  const double r1 = c.measurements[ChannelIndex(c, s + ".R1", s)];
  const double r2 = c.measurements[ChannelIndex(c, s + ".R2", s)];
  const double bb1 = c.measurements[ChannelIndex(c, s + ".BB1", s)];
  const double bb2 = c.measurements[ChannelIndex(c, s + ".BB2", s)];
  const double da = 0.5 * (r1 + r2);
  const double aa1 = 0.5 * (bb1 + bb2);
  return -da * std::cos(aa1);
}

double RasSpeed::Command(double adx, double xofs) const {
  switch (p_.law) {
    case Law::kSpdctr:
      return Spdctr(adx, p_.spd01, p_.spd02, p_.dead_zone, p_.upper);
    case Law::kSpdrec:
      return Spdrec(adx, p_.spd01, p_.spd02, p_.sw, p_.dead_zone, p_.upper);
    case Law::kSpdofc:
      return Spdofc(adx, p_.spd01, p_.spd02, p_.sw, xofs, p_.dead_zone, p_.upper);
  }
  throw InternalError("ras_speed: unknown law");
}

double RasSpeed::OffsetAt(double T, double previous) const {
  if (p_.law != Law::kSpdofc) return 0.0;
  const double atime = p_.time_scale_s * T;  // ATIME = LUC*TIME
  return atime > p_.offset_switch_s ? p_.xofsd : previous;
}

// Once per sample (the DSL DYNAMIC segment for XOFS): the offset switch first, then the law.
void RasSpeed::Update(const GuidanceContext& c, RunMemory* m, Commands& out) const {
  auto* mem = static_cast<RasSpeedMemory*>(m);
  mem->xofs = OffsetAt(c.T, mem->xofs);
  mem->adx = Adx(c);
  mem->speed_cmd = Command(mem->adx, mem->xofs);
  mem->updated = true;
  out[p_.speed.slot] = mem->speed_cmd;
}

// At every integrator stage (the DSL DERIVATIVE section), with the offset the last sample set.
void RasSpeed::EvaluateContinuous(const GuidanceContext& c, const RunMemory* m, Commands& out) const {
  const auto* mem = static_cast<const RasSpeedMemory*>(m);
  const double xofs = mem ? mem->xofs : p_.xofs_initial;
  out[p_.speed.slot] = Command(Adx(c), xofs);
}

void RasSpeed::Record(const RunMemory* m, double* out) const {
  const auto* mem = static_cast<const RasSpeedMemory*>(m);
  out[0] = mem->adx;
  out[1] = mem->xofs;
  out[2] = p_.sw;
  out[3] = mem->speed_cmd;
}

// ---------------------------------------------------------------------------------------
// Factory

std::unique_ptr<GuidanceLaw> MakeRasSpeed(const ConfigNode& c, const BuildContext& ctx) {
  RasSpeedParams p;
  const std::string law = c.Choice("law", {"spdctr", "spdrec", "spdofc"});
  p.law = law == "spdctr" ? Law::kSpdctr : law == "spdrec" ? Law::kSpdrec : Law::kSpdofc;
  p.controlled = ctx.vessel_index;

  // reference: the name of ship A
  {
    ConfigNode r = c.Child("reference");
    const std::string name = r.As<std::string>();
    std::string known;
    std::size_t idx = ctx.vessel_names.size();
    for (std::size_t i = 0; i < ctx.vessel_names.size(); ++i) {
      known += (known.empty() ? "" : ", ") + ctx.vessel_names[i];
      if (ctx.vessel_names[i] == name) idx = i;
    }
    if (idx == ctx.vessel_names.size()) r.Fail("no vessel named '" + name + "'", "vessels: " + known);
    if (idx == ctx.vessel_index)
      r.Fail("the reference vessel must differ from the controlled vessel '" + ctx.vessel + "'",
             "name the supply ship (ship A); vessels: " + known);
    p.reference = idx;
  }

  p.spd01 = c.Number("SPD01", 1.0, 1e-6, 10.0);
  p.spd02 = c.Number("SPD02", ctx.initial_u, -10.0, 10.0);
  if (!(p.spd02 > p.spd01)) {
    std::ostringstream os;
    os << "SPD02 = " << p.spd02 << " must exceed SPD01 = " << p.spd01;
    (c.Has("SPD02") ? c.Child("SPD02") : c)
        .Fail(os.str() + (c.Has("SPD02") ? "" : " (SPD02 defaults to the vessel's initial.u)"),
              "the laws approach from astern: the linear part -ADX*(SPD02-SPD01) is a negative feedback only "
              "for SPD02 > SPD01");
  }
  const double ds = p.spd02 - p.spd01;

  // SW: a number, or `swcl` (Table III-5's 5th-order fit); SPDCTR's threshold is fixed.
  if (p.law == Law::kSpdctr) {
    if (c.Has("SW"))
      c.Child("SW").Fail("SPDCTR has no switching factor: its threshold is fixed at |ADX| = 1.0 L",
                         "remove SW, or use law spdrec/spdofc");
  } else {
    ConfigNode n = c.OptionalChild("SW");
    std::string text = n.IsNull() ? "swcl" : n.As<std::string>();
    if (text == "swcl") {
      if (ds < kSwclMinDs - 1e-12 || ds > kSwclMaxDs + 1e-12) {
        std::ostringstream os;
        os << "SWCL is valid for SPD02 - SPD01 in [0.1, 1.0] only (seed line 5209); here it is " << ds;
        (n.IsNull() ? c : n).Fail(os.str(), "give SW as a number");
      }
      p.sw_from_swcl = true;
      p.sw = Swcl(p.spd01, p.spd02);
    } else {
      double v = 0;
      try {
        v = n.As<double>();
      } catch (const ConfigError&) {
        n.Fail("'" + text + "' is neither a number nor swcl",
               "a positive number (SW*(SPD02-SPD01) is the switching |ADX|), or swcl");
      }
      if (!(v > 0) || !std::isfinite(v)) n.Fail("value " + text + " is out of range", "must be > 0");
      p.sw = v;
    }
  }

  p.dead_zone = c.Number("dead_zone_L", kDeadZoneL, 0.0, 1.0);
  p.upper = c.Choice("upper_branch", {"symmetric", "literal"}, "symmetric") == "symmetric"
                ? UpperBranch::kSymmetric
                : UpperBranch::kLiteral;

  // Longitudinal offset (SPDOFC only).
  if (p.law == Law::kSpdofc) {
    p.xofsd = c.Number("XOFSD", 0.0, -10.0, 10.0);
    p.offset_switch_s = c.Number("offset_switch_s", 450.0, 0.0, INFINITY);
  } else {
    for (const char* k : {"XOFSD", "offset_switch_s"})
      if (c.Has(k))
        c.Child(k).Fail(std::string(k) + " applies to law spdofc only", "remove it, or use law spdofc");
  }
  if (!(ctx.time_scale_s > 0)) throw InternalError("ras_speed: BuildContext::time_scale_s is not set");
  p.time_scale_s = ctx.time_scale_s;

  p.adx_source = c.Choice("adx_source", {"trans", "sensor"}, "trans") == "trans" ? AdxSource::kTrans
                                                                                 : AdxSource::kSensor;
  if (p.adx_source == AdxSource::kSensor) {
    p.sensor = c.Optional<std::string>("sensor", "range_bearing");
  } else if (c.Has("sensor")) {
    c.Child("sensor").Fail("'sensor' is used only with adx_source: sensor",
                           "remove it, or set adx_source: sensor");
  }
  p.per_stage = c.Choice("evaluate", {"per_stage", "per_sample"}, "per_stage") == "per_stage";
  p.speed.name = c.Optional<std::string>("command", p.speed.name);
  return std::make_unique<RasSpeed>(p);
}

}  // namespace helmsman::ras_speed
