#include "helmsman/scenario.hpp"

#include <algorithm>
#include <boost/filesystem.hpp>
#include <cmath>
#include <sstream>

#include "helmsman/units.hpp"

namespace helmsman {

// ---------------------------------------------------------------------------------------
// Loading

struct ScenarioLoader {
  ScenarioLoader(Scenario& scenario, const Registry& registry) : s(scenario), reg(registry) {}
  Scenario& s;
  const Registry& reg;
  // The YAML nodes of the components, for errors found when the channels are connected.
  struct VesselNodes {
    std::vector<ConfigNode> actuators, forces;
    ConfigNode hull_root;  // the hull file
  };
  std::vector<VesselNodes> nodes;
  std::vector<ConfigNode> guidance_nodes, event_nodes;

  static std::string IdOf(const ConfigNode& c, const std::string& type) {
    return c.Optional<std::string>("id", type);
  }

  // The hull file: its model type, its reference length and speed (in SI or in the thesis's
  // feet and knots, helmsman/units.hpp), an optional URDF, and the sections its model and
  // the vessel's components read. Its unused keys are reported once the vessel's components
  // have read theirs (CheckHullKeys).
  std::unique_ptr<Hull> LoadHull(const std::string& hull_file, std::string& type_out,
                                 const std::vector<std::string>& hull_set, ConfigNode& root_out) {
    ConfigNode h = ConfigNode::LoadFile(hull_file, hull_set);
    root_out = h;
    h.Optional<std::string>("name", "");
    h.Optional<std::string>("description", "");
    type_out = h.Require<std::string>("model");
    const auto& factory = reg.GetHull(type_out, h.Child("model"));
    ConfigNode norm = h.Child("normalisation");
    norm.Optional<std::string>("convention", "");
    const bool si = norm.Has("length_m") || norm.Has("speed_m_s");
    double length_ft, speed_kt, time_scale_s;
    if (si) {
      for (const char* k : {"length_ft", "speed_kt"})
        if (norm.Has(k))
          norm.Child(k).Fail("give the reference length and speed in SI or in feet and knots", "not both");
      const double L = norm.Number("length_m", 1e-6, INFINITY), U = norm.Number("speed_m_s", 1e-6, INFINITY);
      length_ft = L * kFtPerM;
      speed_kt = U / kMpsPerKt;
      time_scale_s = L / U;
      if (norm.Has("time_scale_s")) {
        const double given = norm.Number("time_scale_s", 1e-9, INFINITY);
        if (std::fabs(given - time_scale_s) > 1e-6 * time_scale_s)
          norm.Child("time_scale_s")
              .Fail("time_scale_s " + FormatNumber(given, 10) +
                        " differs from L/u1 = " + FormatNumber(time_scale_s, 10) + " s",
                    "omit it (it follows from length_m and speed_m_s) or make them agree");
      }
    } else {
      length_ft = norm.Number("length_ft", 1e-6, INFINITY);
      speed_kt = norm.Number("speed_kt", 1e-6, INFINITY);
      time_scale_s = norm.Number("time_scale_s", 1e-9, INFINITY);
    }
    HullGeometry geometry;
    if (h.Has("geometry")) {
      geometry = LoadHullGeometry(h.Path("geometry"));
      if (std::fabs(geometry.length_ft - length_ft) > 1e-9 * length_ft) {
        norm.Child(si ? "length_m" : "length_ft")
            .Fail("the length " + std::to_string(length_ft) +
                      " ft differs from the URDF's helmsman:particulars length_ft " +
                      std::to_string(geometry.length_ft),
                  "make them equal");
      }
    } else {
      geometry.length_ft = length_ft;  // no URDF: no frames, no rudder joint
    }
    HullContext ctx{&h, geometry, length_ft, speed_kt, time_scale_s};
    auto hull = factory(ctx);
    auto specs = hull->States();
    static const char* kFirst[] = {"x_L", "y_L", "psi_rad", "u", "v", "r"};
    for (int i = 0; i < 6; ++i) {
      if (specs.size() < 6 || specs[i].name != kFirst[i])
        throw InternalError("hull model '" + type_out + "' must declare x_L, y_L, psi_rad, u, v, r first");
    }
    return hull;
  }

  BuildContext Ctx(const Vessel* v, std::size_t index) const {
    BuildContext c;
    c.hull = v ? v->hull.get() : nullptr;
    c.vessel = v ? v->name : "";
    c.vessel_index = index;
    for (const auto& w : s.vessels_) c.vessel_names.push_back(w.name);
    c.time_scale_s = s.time_scale_s_;
    c.length_ft = s.length_ft_;
    c.dt_T = s.integrator_.dt_T;
    if (v) c.initial_u = v->hull_states.specs[3].initial;
    if (v) c.hull_data = &nodes[index].hull_root;
    return c;
  }

  std::size_t VesselRef(const ConfigNode& c, const std::string& key) const {
    ConfigNode k = c.Child(key);
    std::string name = k.As<std::string>();
    std::size_t i = s.VesselIndex(name);
    if (i == std::string::npos) {
      std::string known;
      for (const auto& v : s.vessels_) known += (known.empty() ? "" : ", ") + v.name;
      k.Fail("no vessel named '" + name + "'", "vessels: " + known);
    }
    return i;
  }

  void LoadVessel(const ConfigNode& vn, std::size_t index) {
    Vessel& v = s.vessels_[index];
    v.hull_file = vn.Path("hull");
    // hull_set: ["coefficients.Xdelta=0.00005", ...] changes values of the hull file for
    // this vessel only (coefficient studies, e.g. the thesis's KC1 = 0.00005, seed line 1681).
    std::vector<std::string> hull_set;
    for (const auto& item : vn.OptionalChild("hull_set").Items()) hull_set.push_back(item.As<std::string>());
    v.hull = LoadHull(v.hull_file, v.hull_type, hull_set, nodes[index].hull_root);
    ConfigNode init = vn.OptionalChild("initial");
    auto specs = v.hull->States();
    specs[0].initial = init.Optional<double>("x_L", 0.0);
    specs[1].initial = init.Optional<double>("y_L", 0.0);
    specs[2].initial = init.Optional<double>("psi_deg", 0.0) * kDegToRad;
    specs[3].initial = init.Optional<double>("u", 1.0);
    specs[4].initial = init.Optional<double>("v", 0.0);
    specs[5].initial = init.Optional<double>("r", 0.0);
    v.hull_states.specs = specs;
  }

  void LoadComponents(const ConfigNode& vn, std::size_t index) {
    Vessel& v = s.vessels_[index];
    BuildContext ctx = Ctx(&v, index);
    // The actuators: the scenario's, else the hull file's default `equipment.actuators` (a
    // ship type that comes with its steering gear and propeller).
    ConfigNode eq = nodes[index].hull_root.OptionalChild("equipment");
    std::vector<ConfigNode> act_nodes;
    if (vn.Has("actuators")) {
      act_nodes = vn.Child("actuators").Items();
      eq.OptionalChild("actuators").MarkAllUsed();
    } else {
      act_nodes = eq.OptionalChild("actuators").Items();
    }
    ConfigNode ap = eq.OptionalChild("approach_command");
    if (!ap.IsNull()) {
      v.approach_command = ap.Require<std::string>("name");
      v.approach_guess = ap.Number("guess", -1e9, 1e9);
    }
    for (const auto& a : act_nodes) {
      ActuatorSlot slot;
      slot.type = a.Require<std::string>("type");
      slot.id = IdOf(a, slot.type);
      slot.model = reg.Get<Actuator>(slot.type, a.Child("type"))(a, ctx);
      slot.states.specs = slot.model->States();
      for (const auto& o : v.actuators)
        if (o.id == slot.id) a.Fail("duplicate actuator id '" + slot.id + "'", "give each an 'id:'");
      v.actuators.push_back(std::move(slot));
      nodes[index].actuators.push_back(a);
    }
    for (const auto& f : vn.OptionalChild("forces").Items()) {
      ForceSlot slot;
      slot.type = f.Require<std::string>("type");
      slot.id = IdOf(f, slot.type);
      slot.model = reg.Get<ForceModel>(slot.type, f.Child("type"))(f, ctx);
      v.forces.push_back(std::move(slot));
      nodes[index].forces.push_back(f);
    }
    for (const auto& sn : vn.OptionalChild("sensors").Items()) {
      SensorSlot slot;
      slot.type = sn.Require<std::string>("type");
      slot.id = IdOf(sn, slot.type);
      slot.model = reg.Get<Sensor>(slot.type, sn.Child("type"))(sn, ctx);
      slot.channel_offset = v.channels.size();
      for (const auto& ch : slot.model->Channels()) v.channels.push_back(slot.id + "." + ch);
      v.sensors.push_back(std::move(slot));
    }
  }

  // The scenario name is the default output directory out/<name>.
  static void CheckScenarioName(const ConfigNode& n) {
    const std::string name = n.As<std::string>();
    std::string what;
    if (name.empty())
      what = "the scenario name is empty";
    else if (name == "." || name == "..")
      what = "'" + name + "' is not a scenario name";
    else if (name.find_first_of("/\\") != std::string::npos)
      what = "scenario name '" + name + "' contains '" + name[name.find_first_of("/\\")] + "'";
    if (!what.empty())
      n.Fail(what,
             "the name is the default output directory out/<name>: give a name that is not '.' or '..' "
             "and has no '/' or '\\'");
    // out/<name> must be a valid path: one file-name component (InputLimits::kNameBytes).
    if (name.size() > InputLimits::kNameBytes)
      n.Fail(
          "the scenario name has " + std::to_string(name.size()) + " bytes, longer than the file-name limit",
          "the name is the default output directory out/<name>: at most " +
              std::to_string(InputLimits::kNameBytes) + " bytes");
  }

  // Vessel names prefix the columns of the CSV output (A.x_L) and the state names.
  static void CheckVesselName(const ConfigNode& n) {
    static const char kAllowed[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789_-";
    const std::string name = n.As<std::string>();
    const std::size_t bad = name.find_first_not_of(kAllowed);
    if (!name.empty() && bad == std::string::npos) return;
    std::string what = "the vessel name is empty";
    if (!name.empty()) {
      const char c = name[bad];
      what = "vessel name '" + name + "' contains " +
             (c == ' '              ? "a space"
              : c > ' ' && c <= '~' ? "'" + std::string(1, c) + "'"
                                    : "a control or non-ASCII character");
    }
    n.Fail(what, "use letters, digits, '_' and '-' only (the name prefixes the CSV columns, e.g. A.x_L)");
  }

  void Load(const ConfigNode& root) {
    CheckScenarioName(root.Child("scenario"));
    s.name_ = root.Require<std::string>("scenario");
    s.description_ = root.Optional<std::string>("description", "");
    // time
    ConfigNode t = root.Child("time");
    auto& ic = s.integrator_;
    ic.scheme = t.Optional<std::string>("integrator", "rk4");
    {
      auto known = KnownSchemes();
      bool ok = false;
      for (const auto& k : known) ok = ok || k == ic.scheme;
      if (!ok) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        t.Child("integrator").Fail("unknown integrator '" + ic.scheme + "'", "known integrators: " + list);
      }
    }
    ic.record_every = t.Optional<int>("record_every", 1);
    if (ic.record_every < 1) t.Child("record_every").Fail("must be >= 1", "");
    ic.blowup_limit = t.Number("blowup_limit", 1e6, 1e-12, INFINITY);
    // vessels (names and hulls first: the time scale comes from the hulls)
    auto vnodes = root.Child("vessels").Items();
    if (vnodes.empty()) root.Child("vessels").Fail("no vessels", "list at least one vessel");
    s.vessels_.resize(vnodes.size());
    nodes.resize(vnodes.size());
    for (std::size_t i = 0; i < vnodes.size(); ++i) {
      CheckVesselName(vnodes[i].Child("name"));
      s.vessels_[i].name = vnodes[i].Require<std::string>("name");
      for (std::size_t j = 0; j < i; ++j)
        if (s.vessels_[j].name == s.vessels_[i].name)
          vnodes[i].Child("name").Fail("duplicate vessel name '" + s.vessels_[i].name + "'",
                                       "names must be unique");
      LoadVessel(vnodes[i], i);
    }
    // The scenario's common base is the first vessel's length and time scale L/u1: every
    // position is in its lengths and T = t / time_scale_s. A vessel of another size keeps
    // its own nondimensional u, v, r and coefficients; its hull's derivatives are rescaled
    // (Vessel::time_ratio, length_ratio).
    s.time_scale_s_ = s.vessels_[0].hull->time_scale_s();
    s.length_ft_ = s.vessels_[0].hull->length_ft();
    for (auto& v : s.vessels_) {
      v.time_ratio = s.time_scale_s_ / v.hull->time_scale_s();
      v.length_ratio = v.hull->length_ft() / s.length_ft_;
    }
    // step and end time, in T or in seconds
    auto time_value = [&](const char* kT, const char* ks, bool required, double fallback) {
      bool hasT = t.Has(kT), hasS = t.Has(ks);
      if (hasT && hasS) t.Child(ks).Fail(std::string("give either ") + kT + " or " + ks, "not both");
      if (hasT) return t.Number(kT, 1e-12, INFINITY);
      if (hasS) return t.Number(ks, 1e-12, INFINITY) / s.time_scale_s_;
      if (required) t.FailMissing({kT, ks}, std::string("missing ") + kT + " (or " + ks + ")", "add it");
      return fallback;
    };
    ic.dt_T = time_value("dt_T", "dt_s", false, 0.04);
    ic.t_end_T = time_value("t_end_T", "t_end_s", true, 0);
    // At most max_steps steps (default 1e8, minutes of a small scenario): a mutated or
    // mistyped time that would run for days is refused, not started. The count is formed in
    // double (no integer overflow). `time.max_steps` is the explicit option for more; it is
    // read only when present, so it does not appear among the keys suggested for a typo.
    const double max_steps = t.yaml().IsMap() && t.yaml()["max_steps"] ? t.Number("max_steps", 1, 1e15) : 1e8;
    const double steps = std::ceil(ic.t_end_T / ic.dt_T - 1e-9);
    if (!(steps <= max_steps)) {
      const std::string what = "the run would take " + FormatNumber(steps, 4) + " steps (" +
                               TimeAsWritten(t, "t_end_T", "t_end_s", ic.t_end_T) + " / " +
                               TimeAsWritten(t, "dt_T", "dt_s", ic.dt_T) + ")";
      const std::string allowed =
          "at most " + FormatNumber(max_steps, 15) +
          " steps are allowed: use a larger step or a shorter run, or raise time.max_steps";
      t.Child(t.Has("t_end_s") ? "t_end_s" : "t_end_T").Fail(what, allowed);
    }
    // One step must fit into the run (a longer one would end the run past t_end).
    if (ic.dt_T > ic.t_end_T) {
      const std::string what = "the step " + TimeAsWritten(t, "dt_T", "dt_s", ic.dt_T) +
                               " is longer than the run, " +
                               TimeAsWritten(t, "t_end_T", "t_end_s", ic.t_end_T);
      const std::string allowed = "use a step no longer than t_end_T";
      if (t.Has("dt_T") || t.Has("dt_s")) t.Child(t.Has("dt_s") ? "dt_s" : "dt_T").Fail(what, allowed);
      t.Child(t.Has("t_end_s") ? "t_end_s" : "t_end_T").Fail(what, allowed);
    }
    for (std::size_t i = 0; i < vnodes.size(); ++i) LoadComponents(vnodes[i], i);
    // every key of every hull file has now been read by the hull model or a component
    for (auto& n : nodes) n.hull_root.CheckAllKeysUsed();
    // interactions
    // Either one pair (reference, other) or `pairs: all`: every pair i < j of the scenario,
    // with the earlier vessel as the pair's reference.
    for (const auto& in : root.OptionalChild("interactions").Items()) {
      const std::string type = in.Require<std::string>("type");
      const std::string id = IdOf(in, type);
      const bool per_step = in.Choice("evaluate", {"per_step", "per_stage"}, "per_step") == "per_step";
      std::vector<std::pair<std::size_t, std::size_t>> pairs;
      if (in.Has("pairs")) {
        in.Choice("pairs", {"all"});
        if (in.Has("reference") || in.Has("other"))
          in.Child("pairs").Fail("'pairs: all' replaces 'reference' and 'other'", "give one or the other");
        for (std::size_t i = 0; i < s.vessels_.size(); ++i)
          for (std::size_t j = i + 1; j < s.vessels_.size(); ++j) pairs.emplace_back(i, j);
      } else {
        pairs.emplace_back(VesselRef(in, "reference"), VesselRef(in, "other"));
        if (pairs[0].first == pairs[0].second) in.Child("other").Fail("must differ from 'reference'", "");
      }
      for (const auto& pr : pairs) {
        InteractionSlot slot;
        slot.type = type;
        slot.id =
            pairs.size() > 1 ? id + "." + s.vessels_[pr.first].name + "-" + s.vessels_[pr.second].name : id;
        slot.a = pr.first;
        slot.b = pr.second;
        slot.per_step = per_step;
        slot.model = reg.Get<InteractionModel>(type, in.Child("type"))(in, Ctx(nullptr, 0));
        s.interactions_.push_back(std::move(slot));
      }
    }
    // guidance
    for (const auto& gn : root.OptionalChild("guidance").Items()) {
      GuidanceSlot slot;
      slot.type = gn.Require<std::string>("type");
      slot.id = IdOf(gn, slot.type);
      slot.vessel = VesselRef(gn, "vessel");
      if (gn.Has("period_T") && gn.Has("period_s"))
        gn.Child("period_s").Fail("give period_T or period_s", "not both");
      slot.period_T = gn.Has("period_s") ? gn.Number("period_s", 1e-12, INFINITY) / s.time_scale_s_
                                         : gn.Number("period_T", ic.dt_T, 1e-12, INFINITY);
      double n = slot.period_T / ic.dt_T;
      slot.period_steps = static_cast<int>(std::lround(n));
      if (slot.period_steps < 1 || std::fabs(n - slot.period_steps) > 1e-9 * n)
        gn.Child("period_T")
            .Fail("sample period is not a whole number of integration steps (dt_T = " +
                      std::to_string(ic.dt_T) + ")",
                  "use a multiple of dt_T");
      BuildContext gctx = Ctx(&s.vessels_[slot.vessel], slot.vessel);
      gctx.sensor_channels = s.vessels_[slot.vessel].channels;  // every sensor is loaded by now
      slot.model = reg.Get<GuidanceLaw>(slot.type, gn.Child("type"))(gn, gctx);
      s.has_continuous_guidance_ = s.has_continuous_guidance_ || slot.model->HasContinuousPart();
      s.guidance_.push_back(std::move(slot));
      guidance_nodes.push_back(gn);
    }
    // events
    for (const auto& en : root.OptionalChild("events").Items()) {
      EventSlot slot;
      slot.type = en.Require<std::string>("type");
      std::size_t vi = VesselRef(en, "vessel");
      slot.model = reg.Get<Event>(slot.type, en.Child("type"))(en, Ctx(&s.vessels_[vi], vi));
      slot.vessel = vi;
      event_nodes.push_back(en);
      s.events_.push_back(std::move(slot));
    }
    // monitors: per-step checks that record events
    for (const auto& mn : root.OptionalChild("monitors").Items()) {
      MonitorSlot slot;
      slot.type = mn.Require<std::string>("type");
      slot.id = IdOf(mn, slot.type);
      slot.model = reg.Get<Monitor>(slot.type, mn.Child("type"))(mn, Ctx(nullptr, 0));
      s.monitors_.push_back(std::move(slot));
    }
    // channels: one layout per vessel from the declarations, then every component's slots
    for (std::size_t i = 0; i < vnodes.size(); ++i) BuildLayout(vnodes[i], i);
    for (std::size_t i = 0; i < vnodes.size(); ++i) ConnectVessel(i);
    // state layout
    std::size_t off = 0;
    auto add = [&](StateBlock& b, const std::string& prefix) {
      b.offset = off;
      for (const auto& sp : b.specs) {
        s.state_names_.push_back(prefix + sp.name);
        s.initial_state_.push_back(sp.initial);
        ++off;
      }
    };
    for (auto& v : s.vessels_) {
      add(v.hull_states, v.name + ".");
      for (auto& a : v.actuators) add(a.states, v.name + "." + a.id + ".");
    }
    s.state_size_ = off;
    // initial_states: {<state name without the vessel prefix>: value}, for any state of the
    // vessel (a hull's roll angle phi_rad, an actuator's steering_machine.delta_deg, ...).
    for (std::size_t i = 0; i < vnodes.size(); ++i) {
      ConfigNode is = vnodes[i].OptionalChild("initial_states");
      if (!is.IsNull() && !is.IsMap())
        is.Fail("must be a map of state names to values", "e.g. {phi_rad: 0.05}");
      const std::string prefix = s.vessels_[i].name + ".";
      for (const auto& key : is.Keys()) {
        std::size_t k = s.state_names_.size();
        std::string known;
        for (std::size_t j = 0; j < s.state_names_.size(); ++j) {
          if (s.state_names_[j].compare(0, prefix.size(), prefix) != 0) continue;
          known += (known.empty() ? "" : ", ") + s.state_names_[j].substr(prefix.size());
          if (s.state_names_[j] == prefix + key) k = j;
        }
        if (k == s.state_names_.size())
          is.Child(key).Fail("vessel '" + s.vessels_[i].name + "' has no state '" + key + "'",
                             "its states: " + known);
        s.initial_state_[k] = is.Number(key);
      }
    }
    root.CheckAllKeysUsed();
  }

  static std::vector<std::string> KnownSchemes();

  static std::string Names(const std::vector<ChannelSpec>& specs) {
    std::string out;
    for (const auto& c : specs) out += (out.empty() ? "" : ", ") + c.name;
    return out.empty() ? std::string("(none)") : out;
  }

  // Collects the vessel's channel declarations and checks the connections:
  //  * signals: one writer each (an actuator or force model); a signal an actuator reads is
  //    written by an actuator listed before it; a required read needs a writer;
  //  * commands: read by actuators; written by guidance laws, scripted events and the
  //    `commands:` map (initial values). Precedence within one evaluation: the held value
  //    (`commands:` or the declared initial, then what the last guidance sample set), then
  //    continuous guidance parts, then events in file order. A written command nobody reads,
  //    a required command nothing writes and an unknown name are errors.
  void BuildLayout(const ConfigNode& vn, std::size_t vi) {
    Vessel& v = s.vessels_[vi];
    ChannelLayout& L = v.layout;
    const std::string where_v = "vessel '" + v.name + "'";
    auto add_signal = [&](const ChannelSpec& c) {
      std::size_t k = L.SignalIndex(c.name);
      if (k == std::string::npos) {
        L.signals.push_back(c);
        L.signal_writer.emplace_back();
        k = L.signals.size() - 1;
      }
      return k;
    };
    // writers: actuators, then force models, in file order
    auto write = [&](const std::vector<ChannelSpec>& specs, const std::string& who, const ConfigNode& node) {
      for (const auto& c : specs) {
        const std::size_t k = add_signal(c);
        if (!L.signal_writer[k].empty())
          node.Child("type").Fail(
              "signal '" + c.name + "' of " + where_v + " is written by both " + L.signal_writer[k] +
                  " and " + who,
              "one writer per signal: give one of them another output name, or remove one");
        L.signal_writer[k] = who;
        L.signals[k].initial = c.initial;
        L.signals[k].unit = c.unit;
      }
    };
    for (std::size_t a = 0; a < v.actuators.size(); ++a) {
      const auto& slot = v.actuators[a];
      const std::string who = "actuator '" + slot.id + "' (" + slot.type + ")";
      // reads of earlier actuators' signals
      for (const auto& c : slot.model->SignalsRead()) {
        const std::size_t k = L.SignalIndex(c.name);
        if (k != std::string::npos && !L.signal_writer[k].empty()) continue;
        bool later = false;
        for (std::size_t b = a + 1; b < v.actuators.size(); ++b)
          for (const auto& w : v.actuators[b].model->SignalsWritten()) later = later || w.name == c.name;
        if (later)
          nodes[vi].actuators[a].Child("type").Fail(
              who + " reads signal '" + c.name + "', which an actuator listed after it writes",
              "list the writer before the reader under 'actuators:'");
        if (c.required)
          nodes[vi].actuators[a].Child("type").Fail(
              who + " reads signal '" + c.name + "' [" + c.unit + "], which no component of " + where_v +
                  " writes",
              "add the actuator that writes it before this one; signals written now: " + WrittenSignals(L));
        add_signal(c);
      }
      write(slot.model->SignalsWritten(), who, nodes[vi].actuators[a]);
    }
    for (std::size_t f = 0; f < v.forces.size(); ++f)
      write(v.forces[f].model->SignalsWritten(),
            "force model '" + v.forces[f].id + "' (" + v.forces[f].type + ")", nodes[vi].forces[f]);
    // the hull's reads
    for (const auto& c : v.hull->SignalsRead()) {
      const std::size_t k = L.SignalIndex(c.name);
      if (k != std::string::npos && !L.signal_writer[k].empty()) continue;
      if (c.required)
        vn.Child("hull").Fail("hull model '" + v.hull_type + "' reads signal '" + c.name + "' [" + c.unit +
                                  "], which no component of " + where_v + " writes",
                              "add an actuator that writes it; signals written now: " + WrittenSignals(L));
      add_signal(c);
    }
    // a written signal nobody reads is allowed (recorded as <vessel>.sig.<name>).
    for (std::size_t k = 0; k < L.signals.size(); ++k)
      if (!L.signal_writer[k].empty()) v.recorded_signals.push_back(k);
    v.signal_defaults.v.clear();
    for (const auto& c : L.signals) v.signal_defaults.v.push_back(c.initial);

    // commands read by actuators
    for (const auto& slot : v.actuators) {
      for (const auto& c : slot.model->CommandsRead()) {
        std::size_t k = L.CommandIndex(c.name);
        if (k == std::string::npos) {
          L.commands.push_back(c);
          L.command_readers.emplace_back();
          k = L.commands.size() - 1;
        }
        L.command_readers[k] += (L.command_readers[k].empty() ? "" : ", ") + ("actuator '" + slot.id + "'");
      }
    }
    if (!v.approach_command.empty() && L.CommandIndex(v.approach_command) == std::string::npos)
      nodes[vi]
          .hull_root.Child("equipment")
          .Child("approach_command")
          .Child("name")
          .Fail("no component of " + where_v + " reads a command '" + v.approach_command + "'",
                "commands read on " + v.name + ": " + Names(L.commands));
    std::vector<char> written(L.commands.size(), 0);
    auto check_written = [&](const std::vector<ChannelSpec>& specs, const std::string& who,
                             const ConfigNode& node) {
      for (const auto& c : specs) {
        const std::size_t k = L.CommandIndex(c.name);
        if (k == std::string::npos)
          node.Child("type").Fail(
              who + " writes command '" + c.name + "'" + (c.unit.empty() ? "" : " [" + c.unit + "]") +
                  ", which no component of " + where_v + " reads",
              "commands read on " + v.name + ": " + Names(L.commands) +
                  " (name one of them in its parameters, or add the actuator that reads it)");
        written[k] = 1;
      }
    };
    for (std::size_t g = 0; g < s.guidance_.size(); ++g)
      if (s.guidance_[g].vessel == vi)
        check_written(s.guidance_[g].model->CommandsWritten(), "guidance law '" + s.guidance_[g].id + "'",
                      guidance_nodes[g]);
    for (std::size_t e = 0; e < s.events_.size(); ++e)
      if (s.events_[e].vessel == vi)
        check_written(s.events_[e].model->CommandsWritten(), "event '" + s.events_[e].type + "'",
                      event_nodes[e]);
    // initial values
    v.initial_commands.v.clear();
    for (const auto& c : L.commands) v.initial_commands.v.push_back(c.initial);
    ConfigNode cmd = vn.OptionalChild("commands");
    if (!cmd.IsNull() && !cmd.IsMap())
      cmd.Fail("must be a map of command names to values", "e.g. {rudder_deg: 0}");
    for (const auto& key : cmd.Keys()) {
      const std::size_t k = L.CommandIndex(key);
      if (k == std::string::npos)
        cmd.Child(key).Fail("no component of " + where_v + " reads a command '" + key + "'",
                            "commands read on " + v.name + ": " + Names(L.commands));
      v.initial_commands.v[k] = cmd.Number(key);
      written[k] = 1;
    }
    for (std::size_t k = 0; k < L.commands.size(); ++k)
      if (L.commands[k].required && !written[k])
        vn.Fail("command '" + L.commands[k].name + "' [" + L.commands[k].unit + "] read by " +
                    L.command_readers[k] + " is set by nothing",
                "give it a value under 'commands:' or add a guidance law or event that writes it");
  }

  static std::string WrittenSignals(const ChannelLayout& L) {
    std::string out;
    for (std::size_t k = 0; k < L.signals.size(); ++k)
      if (!L.signal_writer[k].empty()) out += (out.empty() ? "" : ", ") + L.signals[k].name;
    return out.empty() ? std::string("(none)") : out;
  }

  // The slots a component may ask for: the names it declared.
  class Map : public ChannelMap {
   public:
    Map(const ChannelLayout& L, std::vector<ChannelSpec> cmds, std::vector<ChannelSpec> sigs, std::string who)
        : L_(L), cmds_(std::move(cmds)), sigs_(std::move(sigs)), who_(std::move(who)) {}
    std::size_t Command(const std::string& name) const override {
      for (const auto& c : cmds_)
        if (c.name == name) return L_.CommandIndex(name);
      throw InternalError(who_ + " asked for command '" + name + "', which it did not declare");
    }
    std::size_t Signal(const std::string& name) const override {
      for (const auto& c : sigs_)
        if (c.name == name) return L_.SignalIndex(name);
      throw InternalError(who_ + " asked for signal '" + name + "', which it did not declare");
    }
    bool HasCommand(const std::string& name) const override {
      return L_.CommandIndex(name) != std::string::npos;
    }
    bool HasSignal(const std::string& name) const override {
      return L_.SignalIndex(name) != std::string::npos;
    }

   private:
    const ChannelLayout& L_;
    std::vector<ChannelSpec> cmds_, sigs_;
    std::string who_;
  };

  static std::vector<ChannelSpec> Cat(std::vector<ChannelSpec> a, const std::vector<ChannelSpec>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
  }

  void ConnectVessel(std::size_t vi) {
    Vessel& v = s.vessels_[vi];
    const ChannelLayout& L = v.layout;
    v.hull->Connect(Map(L, {}, v.hull->SignalsRead(), "hull " + v.hull_type));
    for (auto& a : v.actuators)
      a.model->Connect(Map(L, a.model->CommandsRead(), Cat(a.model->SignalsWritten(), a.model->SignalsRead()),
                           "actuator " + a.id));
    for (auto& f : v.forces) f.model->Connect(Map(L, {}, f.model->SignalsWritten(), "force model " + f.id));
    for (auto& g : s.guidance_)
      if (g.vessel == vi) g.model->Connect(Map(L, g.model->CommandsWritten(), {}, "guidance law " + g.id));
    for (auto& e : s.events_)
      if (e.vessel == vi) e.model->Connect(Map(L, e.model->CommandsWritten(), {}, "event " + e.type));
  }
};

}  // namespace helmsman

#include <cstdint>
#include <cstring>

#include "helmsman/simulator.hpp"

namespace helmsman {

std::vector<std::string> ScenarioLoader::KnownSchemes() { return KnownSteppers(); }

std::unique_ptr<Scenario> Scenario::Load(const std::string& path, PluginHost& host,
                                         const std::vector<std::string>& overrides) {
  ConfigNode root = ConfigNode::LoadFile(path, overrides);
  std::unique_ptr<Scenario> s(new Scenario());
  s->file_ = path;
  // Extra plugin libraries named by the scenario (paths relative to the file).
  for (const auto& p : root.OptionalChild("plugins").Items()) {
    boost::filesystem::path lp(p.As<std::string>());
    if (lp.is_relative()) lp = boost::filesystem::path(root.Dir()) / lp;
    if (!boost::filesystem::exists(lp))
      p.Fail("plugin library '" + lp.string() + "' does not exist", "check the path");
    bool loaded = false;
    for (const auto& info : host.libraries()) loaded = loaded || info.path == lp.lexically_normal().string();
    if (!loaded) host.LoadLibrary(lp.lexically_normal().string());
    s->plugin_libraries_.push_back(lp.lexically_normal().string());
  }
  ScenarioLoader(*s, host.registry()).Load(root);
  return s;
}

std::size_t ChannelLayout::CommandIndex(const std::string& name) const {
  for (std::size_t i = 0; i < commands.size(); ++i)
    if (commands[i].name == name) return i;
  return std::string::npos;
}

std::size_t ChannelLayout::SignalIndex(const std::string& name) const {
  for (std::size_t i = 0; i < signals.size(); ++i)
    if (signals[i].name == name) return i;
  return std::string::npos;
}

std::size_t Scenario::VesselIndex(const std::string& name) const {
  for (std::size_t i = 0; i < vessels_.size(); ++i)
    if (vessels_[i].name == name) return i;
  return std::string::npos;
}

std::unique_ptr<ScenarioData> Scenario::AllocateData() const { return std::make_unique<ScenarioData>(*this); }

// ---------------------------------------------------------------------------------------
// Run data and the derivative evaluation
//
// The evaluation below runs four or more times per integration step, so it allocates
// nothing, copies no string and calls a model only when its result can change:
//  * the constructor flattens the scenario into a Plan: one array of actuator calls, one of
//    force-model calls, one entry per vessel with pointers to its hull, states, commands,
//    signals and kinematics, so the hot loop follows no chain of slots and vectors;
//  * cmd, signals and the world view are sized once here; each evaluation copies values
//    into them in place;
//  * without continuous guidance, scripted events (which see only T and the commands) are
//    applied before the one actuator pass; with it, the second actuator pass runs only for
//    the vessels whose commands guidance or events changed (else it would recompute the
//    same numbers);
//  * a vessel without force models keeps the effective speed of the actuator pass (its
//    kin_before_forces, the motion its force models would see, is not maintained).

#if defined(__GNUC__)
#define HELMSMAN_HOT_INLINE __attribute__((always_inline)) inline
#define HELMSMAN_NOINLINE __attribute__((noinline))
#define HELMSMAN_HIDDEN __attribute__((visibility("hidden")))
#else
#define HELMSMAN_HOT_INLINE inline
#define HELMSMAN_NOINLINE
#define HELMSMAN_HIDDEN
#endif

// Hidden: its (inline) methods are called directly, not through the PLT of libhelmsman.
struct HELMSMAN_HIDDEN ScenarioData::Plan {
  struct Act {
    const Actuator* model;
    std::size_t x;  // offset of its states
    // Its ActuatorIO, bound once to its memory and its vessel's commands and kinematics:
    // a call sets only T and x.
    mutable ActuatorIO io;
  };
  // An event with the interval of T in which Apply() can change a command (ActiveFrom/To).
  struct Ev {
    const Event* model;
    double from, to;
  };
  struct Force {
    const ForceModel* model;
    RunMemory* memory;
  };
  // Raw pointers and counts, taken once: the loops below then load no vector's begin and end.
  struct Ves {
    const Hull* hull;
    std::size_t x;  // offset of the hull states
    std::size_t hull_states;
    const double* defaults;    // the signal defaults
    const std::size_t* reset;  // the signals reset to them per evaluation (see ResetSignals)
    std::size_t n_reset;
    VesselSignals* s;
    Kinematics* k;
    Kinematics* k_before_forces;
    const Commands* held;
    Commands* cmd;
    const Act *a0, *a1;            // its actuators
    const Force *f0, *f1;          // its force models
    bool kinematics;               // some actuator reads io.kin (Actuator::ReadsKinematics)
    bool scaled;                   // the hull's own L and T differ from the scenario's
    double pos_scale, rate_scale;  // time_ratio * length_ratio, time_ratio * 1.0
  };
  struct Inter {
    const InteractionModel* model;
    const Hull *ha, *hb;
    const Kinematics *ka, *kb;
    VesselSignals *sa, *sb;
    PairForces* held;
    bool per_stage;
  };
  std::vector<Act> acts;
  std::vector<Force> forces;
  std::vector<Ves> ves;
  std::vector<Ev> events;
  std::vector<Inter> inters;
  std::vector<std::size_t> continuous_laws;  // the guidance laws with a continuous part
  bool continuous = false, any_forces = false;
  bool separate = false;  // !continuous && !any_forces && inters.empty() (Derivatives())
  // StageDerivatives(): cmd holds held + the events at every T in [stage_cmd_lo, stage_cmd_hi);
  // both NaN when it may not (Derivatives, EvaluateOutputs and ForgetStageCommands()).
  mutable double stage_cmd_lo = std::numeric_limits<double>::quiet_NaN();
  mutable double stage_cmd_hi = std::numeric_limits<double>::quiet_NaN();
  // Whether every event's Apply() is constant while it is active (Event::ConstantWhileActive);
  // then the commands change only at the events' boundaries (sorted, without repeats).
  bool events_constant = true;
  std::vector<double> event_bounds;
  // The signals ResetSignals() resets, per vessel: those with a writer that does not declare
  // that it assigns them at every call (Actuator::AssignsSignals; one writer per signal).
  std::vector<std::vector<std::size_t>> reset_signals;

  // After cmd was set to held + the events at Tn: the interval of T in which it stays so.
  // With constant events, between the neighbouring boundaries (an event is active at T iff
  // from <= T < to, which no T of the interval changes); else at Tn alone.
  void HoldStageCommands(double Tn) const {
    if (!events_constant) {
      stage_cmd_lo = Tn;
      stage_cmd_hi = std::nextafter(Tn, std::numeric_limits<double>::infinity());
      return;
    }
    const auto hi = std::upper_bound(event_bounds.begin(), event_bounds.end(), Tn);
    stage_cmd_hi = hi == event_bounds.end() ? std::numeric_limits<double>::infinity() : *hi;
    stage_cmd_lo = hi == event_bounds.begin() ? -std::numeric_limits<double>::infinity() : *(hi - 1);
  }
  void ForgetStageCommands() const { stage_cmd_lo = stage_cmd_hi = std::numeric_limits<double>::quiet_NaN(); }

  // EvaluateOutputs() of `d` (defined below).
  void Evaluate(ScenarioData& d, double Tn, const std::vector<double>& xs) const;
  // StageDerivatives()' refresh of the commands (rare: at event edges and after guidance
  // changed them), out of line.
  HELMSMAN_NOINLINE void RefreshStageCommands(double Tn, std::vector<Commands>& cmd) const {
    CopyHeld();
    ApplyEvents(Tn, cmd);
    HoldStageCommands(Tn);
  }
  // The held commands into cmd.
  HELMSMAN_HOT_INLINE void CopyHeld() const {
    for (const Ves& v : ves) {
      // The vectors' storage is read here, per evaluation: a component that assigns a whole
      // vector (commands.v = ...) may have replaced it.
      const std::size_t nc = v.held->v.size();
      const double* h = v.held->v.data();
      double* c = v.cmd->v.data();
      for (std::size_t k = 0; k < nc; ++k) c[k] = h[k];
    }
  }
  // Scripted events, in file order; one outside its active interval is not called.
  HELMSMAN_HOT_INLINE void ApplyEvents(double Tn, std::vector<Commands>& cmd) const {
    for (const Ev& e : events)
      if (Tn >= e.from && Tn < e.to) e.model->Apply(Tn, cmd);
  }
  // Every evaluation starts from the defaults. Only a signal with a writer can differ from
  // its default (components write the signals they declare), so only those are reset, and
  // of them not those that their writer assigns at every call before anything reads them.
  HELMSMAN_HOT_INLINE VesselSignals& ResetSignals(const Ves& v) const {
    VesselSignals& s = *v.s;
    s.X = s.Y = s.N = s.K = 0;
    double* sig = s.v.data();
    for (std::size_t k = 0; k < v.n_reset; ++k) sig[v.reset[k]] = v.defaults[v.reset[k]];
    return s;
  }
  // Actuator outputs -> signals and kinematics of every vessel.
  HELMSMAN_HOT_INLINE void ActuatorPass(double Tn, const double* X) const {
    for (const Ves& v : ves) VesselActuatorPass(v, Tn, X);
  }
  // The same for one vessel (its actuators see only its own commands and kinematics).
  HELMSMAN_HOT_INLINE void VesselActuatorPass(const Ves& v, double Tn, const double* X) const {
    VesselSignals& s = ResetSignals(v);
    const double* hx = X + v.x;
    Kinematics& k = *v.k;
    k = Kinematics{hx[0], hx[1], hx[2], hx[3], hx[4], hx[5]};
    for (const Act* a = v.a0; a != v.a1; ++a) {
      a->io.T = Tn;
      a->io.x = X + a->x;
      a->model->Outputs(a->io, s);
    }
    // Stored as a whole (not k.u alone), so that the next whole-struct read of it is not
    // held up by a partial store.
    const double u = v.hull->EffectiveSpeed(hx, s);
    k = Kinematics{hx[0], hx[1], hx[2], u, hx[4], hx[5]};
  }
  // The actuator outputs of one vessel without its kinematics (none of its actuators reads
  // them, and nothing else does here: see Derivatives()); they keep earlier values.
  HELMSMAN_HOT_INLINE void VesselOutputsOnly(const Ves& v, double Tn, const double* X) const {
    VesselSignals& s = ResetSignals(v);
    for (const Act *a = v.a0, *const a1 = v.a1; a != a1; ++a) {
      a->io.T = Tn;
      a->io.x = X + a->x;
      a->model->Outputs(a->io, s);
    }
  }
  // Force models (with the effective speed after them), then interaction forces.
  HELMSMAN_HOT_INLINE void ForcesAndInteractions(double Tn, const double* X) const {
    if (any_forces) {
      for (const Ves& v : ves) {
        // A vessel without force models keeps the effective speed of the actuator pass
        // (nothing changed its signals since), and has no use for kin_before_forces.
        if (v.f0 == v.f1) continue;
        Kinematics& k = *v.k;
        *v.k_before_forces = k;
        VesselSignals& s = *v.s;
        for (const Force* f = v.f0; f != v.f1; ++f) f->model->Apply(Tn, k, f->memory, s);
        const double u = v.hull->EffectiveSpeed(X + v.x, s);
        k = Kinematics{k.x, k.y, k.psi, u, k.v, k.r};
      }
    }
    for (const Inter& in : inters) {
      if (in.per_stage) *in.held = in.model->Calc(Tn, VesselInfo{in.ha, *in.ka}, VesselInfo{in.hb, *in.kb});
      const PairForces& f = *in.held;
      in.sa->X += f.Xa;
      in.sa->Y += f.Ya;
      in.sa->N += f.Na;
      in.sb->X += f.Xb;
      in.sb->Y += f.Yb;
      in.sb->N += f.Nb;
    }
  }
  // Hull and actuator derivatives from the current outputs.
  HELMSMAN_HOT_INLINE void StateDerivatives(double Tn, const double* X, double* D) const {
    for (const Ves& v : ves) VesselStateDerivatives(v, Tn, X, D);
  }
  // Without continuous guidance, force models or interactions (`separate`), each vessel's
  // derivatives depend on its own outputs alone, so each vessel is evaluated in one pass
  // (Evaluate's order). Its kinematics are read by its actuators alone, if by anything (the
  // hull has the states and signals), so they are computed only when one of them reads them.
  HELMSMAN_HOT_INLINE void SeparateVessels(double Tn, const double* X, double* D) const {
    for (const Ves& v : ves) {
      if (v.kinematics)
        VesselActuatorPass(v, Tn, X);
      else
        VesselOutputsOnly(v, Tn, X);
      HullDerivatives(v, Tn, X, D);
      // The actuators' io.T and io.x are those the pass above set.
      const VesselSignals& s = *v.s;
      for (const Act *a = v.a0, *const a1 = v.a1; a != a1; ++a) a->model->Derivatives(a->io, s, D + a->x);
    }
  }
  HELMSMAN_HOT_INLINE void HullDerivatives(const Ves& v, double Tn, const double* X, double* D) const {
    double* hd = D + v.x;
    v.hull->Derivatives(Tn, X + v.x, *v.s, hd);
    if (v.scaled) {
      // The hull works in its own L and T; positions are in the scenario's lengths and all
      // rates per scenario T: dT_own/dT = time_ratio, x = x_own * length_ratio.
      for (std::size_t k = 0; k < v.hull_states; ++k) hd[k] *= k < 2 ? v.pos_scale : v.rate_scale;
    }
  }
  HELMSMAN_HOT_INLINE void VesselStateDerivatives(const Ves& v, double Tn, const double* X, double* D) const {
    HullDerivatives(v, Tn, X, D);
    for (const Act* a = v.a0; a != v.a1; ++a) {
      a->io.T = Tn;
      a->io.x = X + a->x;
      a->model->Derivatives(a->io, *v.s, D + a->x);
    }
  }
};

// Order of one evaluation:
//  1. actuator outputs (rudder angle, plant speed) with the held commands -> kinematics;
//  2. continuous guidance parts (sensors measured now) and scripted events -> commands;
//  3. for each vessel whose commands changed there, its actuator outputs again (a plant may
//     follow its command algebraically, e.g. the thesis's CDOT2 = SPDCTR(ADX, U01, U02));
//  4. force models (their kin.u excludes the speed offsets they add), effective speed;
//  5. interaction forces (held per step, or evaluated now).
HELMSMAN_HOT_INLINE void ScenarioData::Plan::Evaluate(ScenarioData& d, double Tn,
                                                      const std::vector<double>& xs) const {
  CopyHeld();
  if (!continuous) {
    // Events see only T and the commands, and the first actuator pass would be recomputed
    // after them: apply them first, then one pass.
    ApplyEvents(Tn, d.cmd);
    ActuatorPass(Tn, xs.data());
  } else {
    ActuatorPass(Tn, xs.data());
    const auto& vs = d.scenario_.vessels();
    const WorldView& w = d.RefreshWorld(Tn);
    d.Measure(w);
    const auto& gs = d.scenario_.guidance();
    for (std::size_t g : continuous_laws) {
      const std::size_t vi = gs[g].vessel;
      GuidanceContext c{Tn, w, vi, d.measurements[vi], vs[vi].channels};
      gs[g].model->EvaluateContinuous(c, d.guidance_memory[g].get(), d.cmd[vi]);
    }
    ApplyEvents(Tn, d.cmd);
    // The same commands give the same outputs: a second pass only for the vessels whose
    // commands changed (nothing else between the passes writes signals or kinematics).
    for (const Ves& v : ves)
      if (!SameCommands(*v.cmd, *v.held)) VesselActuatorPass(v, Tn, xs.data());
  }
  ForcesAndInteractions(Tn, xs.data());
}

void ScenarioData::PlanDeleter::Destroy(void* p) { delete static_cast<Plan*>(p); }

ScenarioData::ScenarioData(const Scenario& s) : scenario_(s), plan_(new Plan) {
  const std::size_t n = s.vessels().size();
  x = s.initial_state();
  held.resize(n);
  for (std::size_t i = 0; i < n; ++i) held[i] = s.vessels()[i].initial_commands;
  cmd = held;
  signals.resize(n);
  for (std::size_t i = 0; i < n; ++i) signals[i] = s.vessels()[i].signal_defaults;
  kin.resize(n);
  kin_before_forces.resize(n);
  measurements.resize(n);
  actuator_memory.resize(n);
  force_memory.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vessel& v = s.vessels()[i];
    measurements[i].assign(v.channels.size(), 0.0);
    for (const auto& a : v.actuators) actuator_memory[i].push_back(a.model->AllocateMemory());
    for (const auto& f : v.forces) force_memory[i].push_back(f.model->AllocateMemory());
  }
  held_interaction.resize(s.interactions().size());
  for (const auto& g : s.guidance()) guidance_memory.push_back(g.model->AllocateMemory());
  for (const auto& m : s.monitors()) monitor_memory.push_back(m.model->AllocateMemory());
  world_.vessels.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    world_.vessels.push_back(VesselInfo{s.vessels()[i].hull.get(), kin[i]});
    world_.names.push_back(s.vessels()[i].name);
    world_.commands.push_back(&cmd[i]);
    world_.signals.push_back(&signals[i]);
  }
  // The plan: pointers into the vectors above, which are never resized after this. The
  // actuator and force lists are complete before any vessel points into them.
  Plan& p = *plan_;
  for (std::size_t i = 0; i < n; ++i) {
    const Vessel& v = s.vessels()[i];
    for (std::size_t a = 0; a < v.actuators.size(); ++a)
      p.acts.push_back({v.actuators[a].model.get(), v.actuators[a].states.offset,
                        ActuatorIO{0.0, nullptr, actuator_memory[i][a].get(), cmd[i], kin[i]}});
    for (std::size_t f = 0; f < v.forces.size(); ++f)
      p.forces.push_back({v.forces[f].model.get(), force_memory[i][f].get()});
  }
  const Plan::Act* act = p.acts.data();
  const Plan::Force* force = p.forces.data();
  p.reset_signals.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vessel& v = s.vessels()[i];
    Plan::Ves pv{};
    pv.hull = v.hull.get();
    pv.x = v.hull_states.offset;
    pv.hull_states = v.hull_states.specs.size();
    pv.defaults = v.signal_defaults.v.data();
    // A signal an actuator assigns at every call (AssignsSignals) needs no reset: Outputs()
    // of its one writer sets it before any reader (a later actuator or the hull) sees it.
    std::vector<std::size_t>& reset = p.reset_signals[i];
    for (std::size_t k : v.recorded_signals) {
      bool assigned = false;
      for (const auto& a : v.actuators)
        if (a.model->AssignsSignals())
          for (const auto& w : a.model->SignalsWritten())
            assigned = assigned || w.name == v.layout.signals[k].name;
      if (!assigned) reset.push_back(k);
    }
    pv.reset = reset.data();
    pv.n_reset = reset.size();
    pv.s = &signals[i];
    pv.k = &kin[i];
    pv.k_before_forces = &kin_before_forces[i];
    pv.held = &held[i];
    pv.cmd = &cmd[i];
    pv.a0 = act;
    pv.a1 = act += v.actuators.size();
    pv.f0 = force;
    pv.f1 = force += v.forces.size();
    pv.kinematics = false;
    for (const auto& a : v.actuators) pv.kinematics = pv.kinematics || a.model->ReadsKinematics();
    pv.scaled = v.time_ratio != 1.0 || v.length_ratio != 1.0;
    pv.pos_scale = v.time_ratio * v.length_ratio;
    pv.rate_scale = v.time_ratio * 1.0;
    p.any_forces = p.any_forces || !v.forces.empty();
    p.ves.push_back(pv);
  }
  for (const auto& e : s.events()) {
    p.events.push_back({e.model.get(), e.model->ActiveFrom(), e.model->ActiveTo()});
    p.events_constant = p.events_constant && e.model->ConstantWhileActive();
    // A NaN bound makes the event never active (Tn >= NaN and Tn < NaN are false): it bounds
    // no interval, and it could not be sorted.
    for (double b : {e.model->ActiveFrom(), e.model->ActiveTo()})
      if (!std::isnan(b)) p.event_bounds.push_back(b);
  }
  std::sort(p.event_bounds.begin(), p.event_bounds.end());
  p.event_bounds.erase(std::unique(p.event_bounds.begin(), p.event_bounds.end()), p.event_bounds.end());
  const auto& ins = s.interactions();
  for (std::size_t j = 0; j < ins.size(); ++j) {
    const auto& in = ins[j];
    p.inters.push_back({in.model.get(), s.vessels()[in.a].hull.get(), s.vessels()[in.b].hull.get(),
                        &kin[in.a], &kin[in.b], &signals[in.a], &signals[in.b], &held_interaction[j],
                        !in.per_step});
  }
  p.continuous = s.has_continuous_guidance();
  p.separate = !p.continuous && !p.any_forces && p.inters.empty();
  for (std::size_t g = 0; g < s.guidance().size(); ++g)
    if (s.guidance()[g].model->HasContinuousPart()) p.continuous_laws.push_back(g);
}

void ScenarioData::ActuatorOutputs(double Tn, const std::vector<double>& xs) {
  plan_->ActuatorPass(Tn, xs.data());
}

void ScenarioData::EvaluateOutputs(double Tn, const std::vector<double>& xs) {
  plan_->ForgetStageCommands();
  plan_->Evaluate(*this, Tn, xs);
}

void ScenarioData::Measure() { Measure(RefreshWorld(T)); }

void ScenarioData::Measure(const WorldView& w) {
  for (std::size_t i = 0; i < scenario_.vessels().size(); ++i)
    for (const auto& sn : scenario_.vessels()[i].sensors)
      sn.model->Measure(w, i, measurements[i].data() + sn.channel_offset);
}

void ScenarioData::Derivatives(double Tn, const std::vector<double>& xs, std::vector<double>& dx) {
  // The commands from `held` as it is now, kept for no later call (its caller may change it).
  ForgetStageCommands();
  StageDerivatives(Tn, xs, dx);
  ForgetStageCommands();
}

void ScenarioData::StageDerivatives(double Tn, const std::vector<double>& xs, std::vector<double>& dx) {
  const Plan& p = *plan_;
  if (p.separate) {
    // The commands are held + events at Tn, a function of Tn alone while held is unchanged:
    // those of the last call are kept while Tn stays in the interval in which they hold (the
    // same Tn, as RK4's second and third stages; with constant events, up to the next event
    // boundary; without events, until held changes).
    if (!(Tn >= p.stage_cmd_lo && Tn < p.stage_cmd_hi)) p.RefreshStageCommands(Tn, cmd);
    p.SeparateVessels(Tn, xs.data(), dx.data());
    return;
  }
  p.Evaluate(*this, Tn, xs);
  p.StateDerivatives(Tn, xs.data(), dx.data());
}

void ScenarioData::ForgetStageCommands() { plan_->ForgetStageCommands(); }

void ScenarioData::DerivativesFromOutputs(double Tn, const std::vector<double>& xs, std::vector<double>& dx) {
  plan_->StateDerivatives(Tn, xs.data(), dx.data());
}

const WorldView& ScenarioData::RefreshWorld(double Tw) {
  world_.T = Tw;
  for (std::size_t i = 0; i < world_.vessels.size(); ++i) world_.vessels[i].kin = kin[i];
  return world_;
}

WorldView ScenarioData::World() const {
  WorldView w = world_;
  w.T = T;
  for (std::size_t i = 0; i < w.vessels.size(); ++i) w.vessels[i].kin = kin[i];
  return w;
}

}  // namespace helmsman

// ---------------------------------------------------------------------------------------
// Tunable parameters (per run)

namespace helmsman {

std::vector<std::string> ScenarioData::TunablePaths() const {
  std::vector<std::string> out;
  const auto& gs = scenario_.guidance();
  for (std::size_t i = 0; i < gs.size(); ++i)
    for (const auto& n : gs[i].model->Tunables()) out.push_back("guidance[" + std::to_string(i) + "]." + n);
  return out;
}

void ScenarioData::SetTunable(const std::string& path, double v) {
  auto fail = [&](const std::string& what) {
    std::string known;
    for (const auto& p : TunablePaths()) known += (known.empty() ? "" : ", ") + p;
    throw ConfigError(scenario_.file() + ": error: tunable '" + path + "': " + what +
                      "; known tunables: " + (known.empty() ? std::string("(none)") : known));
  };
  const std::string prefix = "guidance[";
  if (path.compare(0, prefix.size(), prefix) != 0) fail("expected guidance[i].<name>");
  const std::size_t close = path.find(']', prefix.size());
  if (close == std::string::npos || close + 1 >= path.size() || path[close + 1] != '.')
    fail("expected guidance[i].<name>");
  const std::string sel = path.substr(prefix.size(), close - prefix.size());
  const std::string name = path.substr(close + 2);
  const auto& gs = scenario_.guidance();
  std::size_t idx = gs.size();
  if (!sel.empty() && sel.find_first_not_of("0123456789") == std::string::npos) {
    // An index of more than 9 digits is out of range anyway (and too large for stoul).
    if (sel.size() <= 9) idx = static_cast<std::size_t>(std::stoul(sel));
  } else {
    for (std::size_t i = 0; i < gs.size(); ++i)
      if (gs[i].id == sel) idx = i;
  }
  if (idx >= gs.size())
    fail("no guidance law '" + sel + "' (the scenario has " + std::to_string(gs.size()) + ")");
  if (!std::isfinite(v)) fail("value is not finite");
  if (!gs[idx].model->SetTunable(guidance_memory[idx].get(), name, v))
    fail("guidance law '" + gs[idx].id + "' (type " + gs[idx].type + ") has no tunable '" + name + "'");
}

}  // namespace helmsman

// ---------------------------------------------------------------------------------------
// Checked entry points of the model interfaces (model.hpp) and the checked evaluation of a
// whole run (scenario.hpp). Slow on purpose (they build names); never in the hot loop.

namespace helmsman {

std::string CheckContext::Describe() const {
  std::string out;
  if (!vessel.empty())
    out = other_vessel.empty() ? "vessel '" + vessel + "', "
                               : "vessels '" + vessel + "' and '" + other_vessel + "', ";
  return out + role + " '" + id + "' (type " + type + ")";
}

namespace {

std::string Num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

std::string Join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out;
}

// The slot of a declared channel in the vessel's layout; npos without a layout.
std::size_t SlotOf(const std::vector<ChannelSpec>* layout, const std::string& name) {
  if (!layout) return std::string::npos;
  for (std::size_t i = 0; i < layout->size(); ++i)
    if ((*layout)[i].name == name) return i;
  return std::string::npos;
}

// One checked call: collects the non-finite inputs (Go() throws if there are any), then
// checks the outputs one by one.
class Call {
 public:
  Call(const CheckContext& c, const char* method) : c_(c), method_(method) {}
  void In(const std::string& what, double v) {
    if (!std::isfinite(v)) bad_.push_back(what + " = " + Num(v));
  }
  void InStates(const std::vector<StateSpec>& specs, const double* x) {
    for (std::size_t i = 0; i < specs.size(); ++i) In("state '" + specs[i].name + "'", x[i]);
  }
  void InKinematics(const std::string& whose, const Kinematics& k) {
    const double v[6] = {k.x, k.y, k.psi, k.u, k.v, k.r};
    const char* n[6] = {"x", "y", "psi", "u", "v", "r"};
    for (int i = 0; i < 6; ++i) In(whose + "kinematics " + n[i], v[i]);
  }
  void InForces(const VesselSignals& s, const char* which) {
    const double v[4] = {s.X, s.Y, s.N, s.K};
    const char* n[4] = {"X", "Y", "N", "K"};
    for (int i = 0; i < 4; ++i) In(std::string(which) + n[i], v[i]);
  }
  void InSignals(const std::vector<ChannelSpec>& read, const VesselSignals& s) {
    for (const auto& r : read) {
      const std::size_t k = SlotOf(c_.signals, r.name);
      if (k < s.v.size()) In("signal '" + r.name + "'", s.v[k]);
    }
  }
  // Commands may be NaN (unset): they are named only if an output is not finite.
  void InCommands(const std::vector<ChannelSpec>& read, const Commands& cmd) {
    for (const auto& r : read) {
      const std::size_t k = SlotOf(c_.commands, r.name);
      if (k < cmd.v.size() && !std::isfinite(cmd.v[k]))
        unset_.push_back("command '" + r.name + "' = " + Num(cmd.v[k]));
    }
  }
  void Go() const {
    if (bad_.empty()) return;
    Fail("input " + Join(bad_) + (bad_.size() == 1 ? " is" : " are") + " not finite" +
         (unset_.empty() ? "" : " (with " + Join(unset_) + ")"));
  }
  void Out(const std::string& what, double v) const {
    if (std::isfinite(v)) return;
    Fail("returned " + what + " = " + Num(v) +
         (unset_.empty() ? " from finite inputs" : " from the input " + Join(unset_)));
  }
  void OutForces(const VesselSignals& s) const {
    Out("force X", s.X);
    Out("force Y", s.Y);
    Out("moment N", s.N);
    Out("moment K", s.K);
  }
  void OutSignals(const std::vector<ChannelSpec>& written, const VesselSignals& s) const {
    for (const auto& w : written) {
      const std::size_t k = SlotOf(c_.signals, w.name);
      if (k < s.v.size()) Out("signal '" + w.name + "'", s.v[k]);
    }
  }
  // The commands a component writes, before the call: one left NaN (unset) may stay so.
  std::vector<double> Before(const std::vector<ChannelSpec>& written, const Commands& cmd) const {
    std::vector<double> b;
    for (const auto& w : written) {
      const std::size_t k = SlotOf(c_.commands, w.name);
      b.push_back(k < cmd.v.size() ? cmd.v[k] : 0.0);
    }
    return b;
  }
  void OutCommands(const std::vector<ChannelSpec>& written, const std::vector<double>& before,
                   const Commands& cmd) const {
    for (std::size_t i = 0; i < written.size(); ++i) {
      const std::size_t k = SlotOf(c_.commands, written[i].name);
      if (k >= cmd.v.size()) continue;
      const bool unchanged_unset = std::isnan(before[i]) && std::isnan(cmd.v[k]);
      if (!unchanged_unset) Out("command '" + written[i].name + "'", cmd.v[k]);
    }
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw NumericalError(c_.Describe() + ": " + method_ + ": " + what);
  }

 private:
  const CheckContext& c_;
  const char* method_;
  std::vector<std::string> bad_, unset_;
};

void InWorld(Call& call, const WorldView& w) {
  call.In("T", w.T);
  for (std::size_t i = 0; i < w.vessels.size(); ++i)
    call.InKinematics("vessel '" + (i < w.names.size() ? w.names[i] : std::to_string(i)) + "' ",
                      w.vessels[i].kin);
}

// The inputs a guidance law reads: the world view and its measurements, by channel name.
void GuidanceInputs(Call& call, const GuidanceContext& g) {
  InWorld(call, g.world);
  for (std::size_t i = 0; i < g.measurements.size(); ++i)
    call.In("measurement '" + (i < g.channels.size() ? g.channels[i] : std::to_string(i)) + "'",
            g.measurements[i]);
}
}  // namespace

void Hull::CheckedDerivatives(const CheckContext& c, double T, const double* x, const VesselSignals& s,
                              double* dxdT) const {
  Call call(c, "Derivatives");
  const std::vector<StateSpec> specs = States();
  call.In("T", T);
  call.InStates(specs, x);
  call.InForces(s, "external force ");
  call.InSignals(SignalsRead(), s);
  call.Go();
  Derivatives(T, x, s, dxdT);
  for (std::size_t i = 0; i < specs.size(); ++i) call.Out("d/dT of state '" + specs[i].name + "'", dxdT[i]);
}

double Hull::CheckedEffectiveSpeed(const CheckContext& c, const double* x, const VesselSignals& s) const {
  Call call(c, "EffectiveSpeed");
  call.InStates(States(), x);
  call.InSignals(SignalsRead(), s);
  call.Go();
  const double u = EffectiveSpeed(x, s);
  call.Out("effective speed", u);
  return u;
}

void Actuator::CheckedOutputs(const CheckContext& c, const ActuatorIO& io, VesselSignals& s) const {
  Call call(c, "Outputs");
  call.In("T", io.T);
  call.InStates(States(), io.x);
  call.InCommands(CommandsRead(), io.cmd);
  call.InSignals(SignalsRead(), s);
  call.InForces(s, "the sum so far of force ");
  call.Go();
  Outputs(io, s);
  call.OutSignals(SignalsWritten(), s);
  call.OutForces(s);
}

void Actuator::CheckedDerivatives(const CheckContext& c, const ActuatorIO& io, const VesselSignals& s,
                                  double* dxdT) const {
  Call call(c, "Derivatives");
  const std::vector<StateSpec> specs = States();
  call.In("T", io.T);
  call.InStates(specs, io.x);
  call.InCommands(CommandsRead(), io.cmd);
  call.InSignals(SignalsRead(), s);
  call.InSignals(SignalsWritten(), s);
  if (ReadsKinematics()) call.InKinematics("", io.kin);
  call.Go();
  Derivatives(io, s, dxdT);
  for (std::size_t i = 0; i < specs.size(); ++i) call.Out("d/dT of state '" + specs[i].name + "'", dxdT[i]);
}

void ForceModel::CheckedApply(const CheckContext& c, double T, const Kinematics& kin, const RunMemory* m,
                              VesselSignals& s) const {
  Call call(c, "Apply");
  call.In("T", T);
  call.InKinematics("", kin);
  call.InForces(s, "the sum so far of force ");
  call.Go();
  Apply(T, kin, m, s);
  call.OutSignals(SignalsWritten(), s);
  call.OutForces(s);
}

PairForces InteractionModel::CheckedCalc(const CheckContext& c, double T, const VesselInfo& a,
                                         const VesselInfo& b) const {
  Call call(c, "Calc");
  call.In("T", T);
  call.InKinematics("vessel '" + c.vessel + "' ", a.kin);
  call.InKinematics("vessel '" + c.other_vessel + "' ", b.kin);
  call.Go();
  const PairForces f = Calc(T, a, b);
  const double v[6] = {f.Xa, f.Ya, f.Na, f.Xb, f.Yb, f.Nb};
  const std::string n[6] = {"X", "Y", "N", "X", "Y", "N"};
  for (int i = 0; i < 6; ++i)
    call.Out(n[i] + " on vessel '" + (i < 3 ? c.vessel : c.other_vessel) + "'", v[i]);
  return f;
}

void Sensor::CheckedMeasure(const CheckContext& c, const WorldView& w, std::size_t own, double* out) const {
  Call call(c, "Measure");
  InWorld(call, w);
  call.Go();
  Measure(w, own, out);
  const std::vector<std::string> ch = Channels();
  for (std::size_t i = 0; i < ch.size(); ++i) call.Out("channel '" + ch[i] + "'", out[i]);
}

void GuidanceLaw::CheckedUpdate(const CheckContext& c, const GuidanceContext& g, RunMemory* m,
                                Commands& out) const {
  Call call(c, "Update");
  GuidanceInputs(call, g);
  call.Go();
  const std::vector<ChannelSpec> written = CommandsWritten();
  const std::vector<double> before = call.Before(written, out);
  Update(g, m, out);
  call.OutCommands(written, before, out);
}

void GuidanceLaw::CheckedEvaluateContinuous(const CheckContext& c, const GuidanceContext& g,
                                            const RunMemory* m, Commands& out) const {
  Call call(c, "EvaluateContinuous");
  GuidanceInputs(call, g);
  call.Go();
  const std::vector<ChannelSpec> written = CommandsWritten();
  const std::vector<double> before = call.Before(written, out);
  EvaluateContinuous(g, m, out);
  call.OutCommands(written, before, out);
}

void Event::CheckedApply(const CheckContext& c, double T, std::size_t vessel,
                         std::vector<Commands>& cmds) const {
  Call call(c, "Apply");
  call.In("T", T);
  call.Go();
  const std::vector<ChannelSpec> written = CommandsWritten();
  const std::vector<double> before = call.Before(written, cmds.at(vessel));
  Apply(T, cmds);
  call.OutCommands(written, before, cmds[vessel]);
}

void Monitor::CheckedCheck(const CheckContext& c, const WorldView& w, RunMemory* m,
                           std::vector<MonitorEvent>& events) const {
  Call call(c, "Check");
  InWorld(call, w);
  call.Go();
  Check(w, m, events);
}

// ---------------------------------------------------------------------------------------
// The checked evaluation of a whole run.

namespace {
CheckContext Context(const Vessel& v, const std::string& role, const std::string& id,
                     const std::string& type) {
  return CheckContext{v.name, role, id, type, "", &v.layout.commands, &v.layout.signals};
}
}  // namespace

CheckContext HullContextOf(const Vessel& v) {
  return Context(v, "hull", boost::filesystem::path(v.hull_file).stem().string(), v.hull_type);
}
CheckContext ActuatorContextOf(const Vessel& v, const ActuatorSlot& a) {
  return Context(v, "actuator", a.id, a.type);
}
CheckContext ForceContextOf(const Vessel& v, const ForceSlot& f) {
  return Context(v, "force model", f.id, f.type);
}
CheckContext SensorContextOf(const Vessel& v, const SensorSlot& sn) {
  return Context(v, "sensor", sn.id, sn.type);
}
CheckContext InteractionContextOf(const Scenario& s, const InteractionSlot& in) {
  return CheckContext{s.vessels()[in.a].name, "interaction", in.id,  in.type,
                      s.vessels()[in.b].name, nullptr,       nullptr};
}
CheckContext GuidanceContextOf(const Scenario& s, const GuidanceSlot& g) {
  return Context(s.vessels()[g.vessel], "guidance law", g.id, g.type);
}
CheckContext EventContextOf(const Scenario& s, const EventSlot& e) {
  return Context(s.vessels()[e.vessel], "event", e.type, e.type);
}
CheckContext MonitorContextOf(const MonitorSlot& m) {
  return CheckContext{"", "monitor", m.id, m.type, "", nullptr, nullptr};
}

void CheckedEvaluation(ScenarioData& d, double T, const std::vector<double>& x, std::vector<double>& dxdT) {
  const Scenario& s = d.scenario();
  const auto& vs = s.vessels();
  if (x.size() != s.state_size() || dxdT.size() != s.state_size())
    throw InternalError("CheckedEvaluation: state of size " + std::to_string(x.size()) + " for " +
                        std::to_string(s.state_size()));
  // Actuator outputs, then the hull's effective speed, for every vessel.
  auto actuators = [&]() {
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const Vessel& v = vs[i];
      VesselSignals& sig = d.signals[i];
      sig.X = sig.Y = sig.N = sig.K = 0;
      sig.v = v.signal_defaults.v;
      const double* hx = x.data() + v.hull_states.offset;
      d.kin[i] = Kinematics{hx[0], hx[1], hx[2], hx[3], hx[4], hx[5]};
      for (std::size_t a = 0; a < v.actuators.size(); ++a) {
        const ActuatorIO io{T, x.data() + v.actuators[a].states.offset, d.actuator_memory[i][a].get(),
                            d.cmd[i], d.kin[i]};
        v.actuators[a].model->CheckedOutputs(ActuatorContextOf(v, v.actuators[a]), io, sig);
      }
      d.kin[i].u = v.hull->CheckedEffectiveSpeed(HullContextOf(v), hx, sig);
    }
  };
  // Force models (they see the motion without their own speed offsets), effective speed.
  auto forces = [&]() {
    for (std::size_t i = 0; i < vs.size(); ++i) {
      const Vessel& v = vs[i];
      if (v.forces.empty()) continue;
      d.kin_before_forces[i] = d.kin[i];
      for (std::size_t f = 0; f < v.forces.size(); ++f)
        v.forces[f].model->CheckedApply(ForceContextOf(v, v.forces[f]), T, d.kin_before_forces[i],
                                        d.force_memory[i][f].get(), d.signals[i]);
      d.kin[i].u =
          v.hull->CheckedEffectiveSpeed(HullContextOf(v), x.data() + v.hull_states.offset, d.signals[i]);
    }
  };
  auto measure = [&]() -> const WorldView& {
    const WorldView& w = d.RefreshWorld(T);
    for (std::size_t i = 0; i < vs.size(); ++i)
      for (const auto& sn : vs[i].sensors)
        sn.model->CheckedMeasure(SensorContextOf(vs[i], sn), w, i,
                                 d.measurements[i].data() + sn.channel_offset);
    return w;
  };
  // 1. Outputs with the held commands, then what a step's start reads: sensors, monitors,
  //    guidance samples (into the held commands).
  for (std::size_t i = 0; i < vs.size(); ++i) d.cmd[i] = d.held[i];
  actuators();
  forces();
  {
    const WorldView& w = measure();
    std::vector<MonitorEvent> ignored;
    const auto& ms = s.monitors();
    for (std::size_t m = 0; m < ms.size(); ++m)
      ms[m].model->CheckedCheck(MonitorContextOf(ms[m]), w, d.monitor_memory[m].get(), ignored);
    const auto& gs = s.guidance();
    for (std::size_t g = 0; g < gs.size(); ++g) {
      const std::size_t vi = gs[g].vessel;
      GuidanceContext c{T, w, vi, d.measurements[vi], vs[vi].channels};
      gs[g].model->CheckedUpdate(GuidanceContextOf(s, gs[g]), c, d.guidance_memory[g].get(), d.held[vi]);
    }
  }
  // 2. The evaluation of one stage: outputs, continuous guidance, events, outputs again,
  //    force models and interactions.
  for (std::size_t i = 0; i < vs.size(); ++i) d.cmd[i] = d.held[i];
  actuators();
  {
    const WorldView& w = measure();
    const auto& gs = s.guidance();
    for (std::size_t g = 0; g < gs.size(); ++g) {
      if (!gs[g].model->HasContinuousPart()) continue;
      const std::size_t vi = gs[g].vessel;
      GuidanceContext c{T, w, vi, d.measurements[vi], vs[vi].channels};
      gs[g].model->CheckedEvaluateContinuous(GuidanceContextOf(s, gs[g]), c, d.guidance_memory[g].get(),
                                             d.cmd[vi]);
    }
  }
  for (const auto& e : s.events()) e.model->CheckedApply(EventContextOf(s, e), T, e.vessel, d.cmd);
  actuators();
  forces();
  const auto& ins = s.interactions();
  for (std::size_t j = 0; j < ins.size(); ++j) {
    const auto& in = ins[j];
    const PairForces f =
        in.model->CheckedCalc(InteractionContextOf(s, in), T, VesselInfo{vs[in.a].hull.get(), d.kin[in.a]},
                              VesselInfo{vs[in.b].hull.get(), d.kin[in.b]});
    d.held_interaction[j] = f;
    d.signals[in.a].X += f.Xa;
    d.signals[in.a].Y += f.Ya;
    d.signals[in.a].N += f.Na;
    d.signals[in.b].X += f.Xb;
    d.signals[in.b].Y += f.Yb;
    d.signals[in.b].N += f.Nb;
  }
  // 3. The hull and actuator derivatives (a hull with its own L and T scaled as in the run).
  for (std::size_t i = 0; i < vs.size(); ++i) {
    const Vessel& v = vs[i];
    double* hd = dxdT.data() + v.hull_states.offset;
    v.hull->CheckedDerivatives(HullContextOf(v), T, x.data() + v.hull_states.offset, d.signals[i], hd);
    for (std::size_t k = 0; k < v.hull_states.specs.size(); ++k)
      hd[k] *= k < 2 ? v.time_ratio * v.length_ratio : v.time_ratio;
    for (std::size_t a = 0; a < v.actuators.size(); ++a) {
      const ActuatorIO io{T, x.data() + v.actuators[a].states.offset, d.actuator_memory[i][a].get(), d.cmd[i],
                          d.kin[i]};
      v.actuators[a].model->CheckedDerivatives(ActuatorContextOf(v, v.actuators[a]), io, d.signals[i],
                                               dxdT.data() + v.actuators[a].states.offset);
    }
  }
}

std::string DiagnoseNonFinite(ScenarioData& d, double T, const std::vector<double>& x) {
  try {
    std::vector<double> dxdT(x.size(), 0.0);
    CheckedEvaluation(d, T, x, dxdT);
  } catch (const NumericalError& e) {
    return e.what();
  } catch (const std::exception& e) {  // a component that throws on a non-finite input
    return std::string("the checked evaluation stopped: ") + e.what();
  }
  return "";
}

}  // namespace helmsman
