#include "deck_sim/scenario.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "deck_sim/scenario_fields.h"

namespace deck_sim {

namespace dp = deck_landing::params;
using FieldType = dp::Field::Type;

namespace {

[[noreturn]] void failKey(const std::string& key, const std::string& what) {
  throw ScenarioError("scenario key '" + key + "': " + what);
}

std::string joinKey(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}

// A choice's names as "a, b or c".
std::string choiceNames(const dp::Field& field) {
  std::string text;
  const std::vector<std::string>& names = field.choice.names;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + names[i];
  return text;
}

// ------------------------------------------------------------------------------------------------
// Reading: every key of the file must be a field, a list or a section of the field list.

// `n` as a T, or ScenarioError "scenario key '<key>': expected <expected>" when it is not a scalar,
// yaml-cpp cannot convert it or `accept(text, value)` refuses it.
template <typename T, typename Accept>
T scalar(const YAML::Node& n, const std::string& key, const char* expected, Accept accept) {
  try {
    if (n.IsScalar()) {
      const T value = n.as<T>();
      if (accept(n.Scalar(), value))
        return value;
    }
  } catch (const YAML::Exception&) {
  }
  failKey(key, std::string("expected ") + expected);
}
template <typename T>
T scalar(const YAML::Node& n, const std::string& key, const char* expected) {
  return scalar<T>(n, key, expected, [](const std::string&, const T&) { return true; });
}

double finiteNumber(const YAML::Node& n, const std::string& key) {
  // ".nan" and ".inf" are numbers to yaml-cpp but not to a scenario.
  return scalar<double>(n, key, "a finite number",
                        [](const std::string&, double v) { return std::isfinite(v); });
}

// Sets `field` from `n`; `key` names it in messages. Ranges are validate()'s.
void readField(const dp::Field& field, const YAML::Node& n, const std::string& key) {
  switch (field.type) {
    case FieldType::kReal:
      *field.real = finiteNumber(n, key);
      break;
    case FieldType::kInteger:
      field.setInteger(scalar<int>(n, key, "an integer"));
      break;
    case FieldType::kUnsigned:
      // yaml-cpp would wrap "-1" around to a huge unsigned number: the text must not be negative.
      *field.unsigned_integer = scalar<std::uint64_t>(
          n, key, "a non-negative integer",
          [](const std::string& text, std::uint64_t) { return !text.empty() && text[0] != '-'; });
      break;
    case FieldType::kBoolean:
      *field.boolean = scalar<bool>(n, key, "true or false");
      break;
    case FieldType::kText:
      *field.text = scalar<std::string>(n, key, "a string");
      break;
    case FieldType::kChoice: {
      const std::string name = scalar<std::string>(n, key, "a string");
      if (!field.choice.set(name))
        failKey(key, "'" + name + "' is not " + choiceNames(field));
      break;
    }
    case FieldType::kVector:
      if (!n.IsSequence() || n.size() != static_cast<std::size_t>(field.size))
        failKey(key, "expected a list of " + std::to_string(field.size) + " numbers");
      for (int i = 0; i < field.size; ++i)
        field.vector[i] = finiteNumber(n[i], key + "[" + std::to_string(i) + "]");
      break;
  }
}

// One item of a list: a map of the item's own keys; `required` keys must be there.
void readItem(const YAML::Node& n, const std::string& path, const dp::FieldList& fields,
              const std::vector<std::string>& required) {
  if (!n.IsMap())
    failKey(path, "must be a map");
  for (const auto& entry : n) {
    const std::string key = entry.first.as<std::string>();
    const auto field = std::find_if(fields.begin(), fields.end(),
                                    [&](const dp::Field& f) { return f.name == key; });
    if (field == fields.end())
      failKey(path + "." + key, "unknown key");
    readField(*field, entry.second, path + "." + key);
  }
  for (const std::string& key : required) {
    if (n[key])
      continue;
    const auto field = std::find_if(fields.begin(), fields.end(),
                                    [&](const dp::Field& f) { return f.name == key; });
    const bool named = field != fields.end() && field->type == FieldType::kChoice;
    failKey(path + "." + key, "missing" + (named ? " (" + choiceNames(*field) + ")" : ""));
  }
}

// The list's items from `n`, replacing the ones it had.
void readList(const ItemList& list, const YAML::Node& n) {
  if (!n.IsSequence())
    failKey(list.name, "expected a list");
  if (list.fixed_size != 0 && n.size() != list.fixed_size)
    failKey(list.name, "expected " + std::to_string(list.fixed_size) + " items");
  list.reset(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    readItem(n[i], list.name + "[" + std::to_string(i) + "]", list.item(i), list.required);
  }
}

// The scenario's keys by full name, and the sections (every prefix of a name before a '.').
class FieldIndex {
 public:
  explicit FieldIndex(const ScenarioFields& fields) {
    for (const ScenarioEntry& entry : fields) {
      entries_[entry.name()] = &entry;
      for (std::size_t dot = entry.name().find('.'); dot != std::string::npos;
           dot = entry.name().find('.', dot + 1))
        sections_.insert(entry.name().substr(0, dot));
    }
  }

  // Reads the map `n` at `path` ("" for the top): a field, a list or a section for each key.
  void readMap(const YAML::Node& n, const std::string& path) const {
    if (!n.IsMap())
      failKey(path.empty() ? "<top>" : path, "must be a map");
    for (const auto& item : n) {
      const std::string key = joinKey(path, item.first.as<std::string>());
      const auto entry = entries_.find(key);
      if (entry != entries_.end() && entry->second->list)
        readList(*entry->second->list, item.second);
      else if (entry != entries_.end())
        readField(entry->second->field, item.second, key);
      else if (sections_.count(key))
        readMap(item.second, key);
      else
        failKey(key, "unknown key");
    }
  }

 private:
  std::map<std::string, const ScenarioEntry*> entries_;
  std::set<std::string> sections_;
};

void parseInto(const YAML::Node& root, Scenario* s) {
  if (root.IsNull())
    return;  // an empty file: all defaults
  const ScenarioFields fields = scenarioFields(*s);
  FieldIndex(fields).readMap(root, "");
}

// ------------------------------------------------------------------------------------------------
// Validation: each field within its bounds (the list's), then the checks that relate fields.

std::string numberText(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// "must be positive", "must lie in [0, 2] s", ... for the field's bounds.
std::string boundsText(const dp::Field& field) {
  const dp::Bounds& b = field.bounds;
  const std::string unit = std::string(field.unit) == "-" ? "" : std::string(" ") + field.unit;
  if (b.low == 0.0 && b.high == INFINITY)
    return b.low_open ? "must be positive" : "must not be negative";
  if (b.low == -INFINITY && b.high == INFINITY)
    return "must be finite";
  if (b.high == INFINITY)
    return (b.low_open ? "must be above " : "must be at least ") + numberText(b.low) + unit;
  return "must lie in " + std::string(b.low_open ? "(" : "[") + numberText(b.low) + ", " +
         numberText(b.high) + (b.high_open ? ")" : "]") + unit;
}

void checkField(const dp::Field& field, const std::string& key) {
  if (field.problem().empty())
    return;
  switch (field.type) {
    case FieldType::kVector:
      failKey(key, "each of its " + std::to_string(field.size) + " numbers " + boundsText(field));
    case FieldType::kChoice:
      failKey(key, "must be " + choiceNames(field));
    case FieldType::kText:
      failKey(key, "must not be empty");
    default:
      failKey(key, boundsText(field));
  }
}

void checkFields(const ScenarioFields& fields) {
  for (const ScenarioEntry& entry : fields) {
    if (!entry.list) {
      checkField(entry.field, entry.field.name);
      continue;
    }
    for (std::size_t i = 0; i < entry.list->size(); ++i) {
      const std::string path = entry.list->name + "[" + std::to_string(i) + "]";
      for (const dp::Field& field : entry.list->item(i))
        checkField(field, path + "." + field.name);
    }
  }
}

void check(bool ok, const std::string& key, const std::string& what) {
  if (!ok)
    failKey(key, what);
}

// isValid() messages start with the field's name: prefix them with the section's key.
void checkStruct(bool ok, const std::string& section, const std::string& why) {
  if (!ok) {
    const size_t space = why.find(' ');
    throw ScenarioError("scenario key '" + section + "." + why.substr(0, space) +
                        "':" + (space == std::string::npos ? std::string() : why.substr(space)));
  }
}

bool divides(double physics_hz, double rate_hz) {
  const double ratio = physics_hz / rate_hz;
  return std::fabs(ratio - std::round(ratio)) < 1e-9 && std::round(ratio) >= 1.0;
}

// The checks of how the parts' fields relate (their own isValid()), named under their sections.
void checkParts(const Scenario& s) {
  std::string why;
  checkStruct(s.deck.emulator.isValid(&why), "deck.emulator", why);
  checkStruct(s.deck.ship.isValid(&why), "deck.ship", why);
  checkStruct(s.deck.sea.isValid(&why), "deck.ship.sea", why);
  checkStruct(s.pad.isValid(&why), "pad", why);
  checkStruct(s.drone.isValid(&why), "drone", why);
  checkStruct(s.optical_flow.isValid(&why), "drone.optical_flow", why);
  checkStruct(s.imu.isValid(&why), "imu", why);
  checkStruct(s.sonar.isValid(&why), "sonar", why);
  checkStruct(s.front_camera.isValid(&why), "cameras.front", why);
  checkStruct(s.bottom_camera.isValid(&why), "cameras.bottom", why);
  checkStruct(s.front_camera_model.isValid(&why), "cameras.front", why);
  checkStruct(s.bottom_camera_model.isValid(&why), "cameras.bottom", why);
  checkStruct(s.sceneParams().isValid(&why), "render", why);
}

}  // namespace

void Scenario::validate() const {
  Scenario copy = *this;  // the field list points into a scenario it may change
  checkFields(scenarioFields(copy));
  check(divides(physics_rate_hz, camera_rate_hz), "camera_rate_hz",
        "must be positive and divide physics_rate_hz");
  check(divides(physics_rate_hz, imu.rate_hz), "imu.rate_hz",
        "must be positive and divide physics_rate_hz");
  check(divides(physics_rate_hz, sonar.rate_hz), "sonar.rate_hz",
        "must be positive and divide physics_rate_hz");
  check(initial.position_m.head<2>().norm() < 1000.0, "initial.position_m",
        "must lie within 1 km of N's origin");
  check(!initial.flying || initial.position_m.z() > deck.floor_height_m + 0.1, "initial.position_m",
        "a flying start must be at least 0.1 m above the floor");
  check(deck.position_m.z() >= deck.floor_height_m, "deck.position_m",
        "must not be below the floor");
  check(command_link.rate_hz == 0.0 ||
            (command_link.rate_hz >= 1.0 && command_link.rate_hz <= physics_rate_hz),
        "drone.command_link.rate_hz", "must be 0 (at once) or lie in [1, physics_rate_hz] Hz");
  check(front_camera_lens_in_body_m.norm() < 1.0, "cameras.front.lens_in_body_m",
        "must lie within 1 m of B");
  check(wind.steady_mps.norm() <= 20.0, "wind.steady_mps", "must be at most 20 m/s");
  check(wind.turbulence == TurbulenceModel::kNone || wind.turbulenceW20() > 0.0,
        "wind.turbulence.wind_speed_20ft_mps",
        "dryden needs a wind speed: set it, or a non-zero wind.steady_mps");
  for (std::size_t i = 0; i < faults.clock_jumps.size(); ++i) {
    check(faults.clock_jumps[i].jump_s != 0.0,
          "faults.clock_jumps[" + std::to_string(i) + "].jump_s",
          "must be non-zero, at most 3600 s");
  }
  checkParts(*this);
}

SceneParams Scenario::sceneParams() const {
  SceneParams scene = render;
  scene.pad = pad;
  scene.floor_height_m = deck.floor_height_m;
  scene.deck_surface_size_m = deck.model == DeckModelType::kShip
                                  ? Eigen::Vector2d(deck.ship.deck_length_m, deck.ship.deck_width_m)
                                  : Eigen::Vector2d::Zero();
  return scene;
}

const char* deckModelName(DeckModelType model) {
  switch (model) {
    case DeckModelType::kStationary:
      return "stationary";
    case DeckModelType::kEmulator:
      return "emulator";
    case DeckModelType::kShip:
      return "ship";
  }
  return "unknown";
}

// ------------------------------------------------------------------------------------------------
// Writing: the list's order, each section a block map, each list's item a flow map.

namespace {

void emitField(YAML::Emitter* out, const dp::Field& field, const std::string& key) {
  *out << YAML::Key << key << YAML::Value;
  switch (field.type) {
    case FieldType::kReal:
      *out << *field.real;
      break;
    case FieldType::kInteger:
      *out << field.integerValue();
      break;
    case FieldType::kUnsigned:
      *out << *field.unsigned_integer;
      break;
    case FieldType::kBoolean:
      *out << *field.boolean;
      break;
    case FieldType::kText:
      *out << *field.text;
      break;
    case FieldType::kChoice:
      *out << field.choice.get();
      break;
    case FieldType::kVector:
      *out << YAML::Flow << YAML::BeginSeq;
      for (int i = 0; i < field.size; ++i)
        *out << field.vector[i];
      *out << YAML::EndSeq;
      break;
  }
}

void emitList(YAML::Emitter* out, const ItemList& list, const std::string& key) {
  *out << YAML::Key << key << YAML::Value << YAML::BeginSeq;
  for (std::size_t i = 0; i < list.size(); ++i) {
    *out << YAML::Flow << YAML::BeginMap;
    for (const dp::Field& field : list.item(i))
      emitField(out, field, field.name);
    *out << YAML::EndMap;
  }
  *out << YAML::EndSeq;
}

// "a.b.c" as {"a", "b", "c"}.
std::vector<std::string> splitKey(const std::string& name) {
  std::vector<std::string> parts;
  std::stringstream in(name);
  for (std::string part; std::getline(in, part, '.');)
    parts.push_back(part);
  return parts;
}

}  // namespace

std::string scenarioToYaml(const Scenario& scenario) {
  Scenario copy = scenario;  // the field list points into a scenario it may change
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::BeginMap;
  std::vector<std::string> open;  // the sections the emitter is in, outermost first
  for (const ScenarioEntry& entry : scenarioFields(copy)) {
    std::vector<std::string> parts = splitKey(entry.name());
    const std::string key = parts.back();
    parts.pop_back();
    std::size_t common = 0;
    while (common < open.size() && common < parts.size() && open[common] == parts[common])
      ++common;
    for (; open.size() > common; open.pop_back())
      out << YAML::EndMap;
    for (; open.size() < parts.size(); open.push_back(parts[open.size()]))
      out << YAML::Key << parts[open.size()] << YAML::Value << YAML::BeginMap;
    if (entry.list)
      emitList(&out, *entry.list, key);
    else
      emitField(&out, entry.field, key);
  }
  for (; !open.empty(); open.pop_back())
    out << YAML::EndMap;
  out << YAML::EndMap;
  return out.c_str();
}

namespace {

YAML::Node loadYaml(const std::string& yaml_text) {
  try {
    return YAML::Load(yaml_text);
  } catch (const YAML::Exception& error) {
    throw ScenarioError(std::string("scenario: not valid YAML: ") + error.what());
  }
}

std::string readFile(const std::string& path, const std::string& included_from) {
  std::ifstream file(path);
  if (!file) {
    throw ScenarioError("scenario file '" + path + "'" +
                        (included_from.empty() ? "" : " (included from '" + included_from + "')") +
                        " cannot be read");
  }
  std::stringstream text;
  text << file.rdbuf();
  return text.str();
}

// `over` laid over `base`: maps merge key by key (recursively), anything else replaces.
void mergeInto(YAML::Node base, const YAML::Node& over) {
  for (const auto& entry : over) {
    const std::string key = entry.first.as<std::string>();
    YAML::Node existing = base[key];
    if (existing.IsMap() && entry.second.IsMap()) {
      mergeInto(existing, entry.second);
    } else {
      base[key] = YAML::Clone(entry.second);
    }
  }
}

std::string directoryOf(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

// The paths an `include:` names (one path or a list), relative to `include_dir` unless absolute.
std::vector<std::string> includedPaths(const YAML::Node& include, const std::string& include_dir,
                                       const std::string& where) {
  std::vector<std::string> names;
  const std::string error = "scenario key 'include'" + where + ": expected a path or a list of paths";
  if (include.IsScalar()) {
    names.push_back(include.Scalar());
  } else if (include.IsSequence()) {
    for (const YAML::Node& item : include) {
      if (!item.IsScalar())
        throw ScenarioError(error);
      names.push_back(item.Scalar());
    }
  } else {
    throw ScenarioError(error);
  }
  for (std::string& name : names) {
    if (name.empty())
      throw ScenarioError(error);
    if (name[0] != '/')
      name = include_dir + name;
  }
  return names;
}

// The YAML of `root` with its includes resolved: each included file (its own includes resolved
// first) in the order listed, then `root`'s own keys over them. `chain` holds the files being read,
// outermost first, to refuse a cycle; `source` names `root` in messages ("" for text). Each file's
// keys are checked on their own as well, so that an unknown key or a wrong type names its file.
YAML::Node resolveIncludes(const YAML::Node& root, const std::string& include_dir,
                           const std::string& source, std::vector<std::string>* chain) {
  if (!root.IsMap() || !root["include"])
    return root;
  const std::string where = source.empty() ? "" : " in '" + source + "'";
  YAML::Node merged(YAML::NodeType::Map);
  for (const std::string& path : includedPaths(root["include"], include_dir, where)) {
    if (std::find(chain->begin(), chain->end(), path) != chain->end()) {
      std::string cycle;
      for (const std::string& file : *chain)
        cycle += "'" + file + "' -> ";
      throw ScenarioError("scenario file '" + path + "': include cycle " + cycle + "'" + path +
                          "'");
    }
    const YAML::Node text = loadYaml(readFile(path, source));
    chain->push_back(path);
    YAML::Node included;
    try {
      included = resolveIncludes(text, directoryOf(path), path, chain);
      Scenario unused;
      parseInto(included, &unused);  // its own keys and types, named in its own file
    } catch (const ScenarioError& error) {
      const std::string what = error.what();
      throw ScenarioError(what.rfind("scenario file '", 0) == 0 ? what : path + ": " + what);
    }
    chain->pop_back();
    if (included.IsMap())
      mergeInto(merged, included);
  }
  YAML::Node own = YAML::Clone(root);
  own.remove("include");
  mergeInto(merged, own);
  return merged;
}

Scenario parseResolved(const YAML::Node& root, const std::string& include_dir,
                       const std::string& source) {
  std::vector<std::string> chain;
  if (!source.empty())
    chain.push_back(source);
  Scenario scenario;
  parseInto(resolveIncludes(root, include_dir, source, &chain), &scenario);
  scenario.validate();
  return scenario;
}

}  // namespace

Scenario parseScenario(const std::string& yaml_text, const std::string& include_dir) {
  std::string dir = include_dir;
  if (!dir.empty() && dir.back() != '/')
    dir += '/';
  return parseResolved(loadYaml(yaml_text), dir, "");
}

Scenario loadScenario(const std::string& path) {
  const std::string text = readFile(path, "");
  try {
    return parseResolved(loadYaml(text), directoryOf(path), path);
  } catch (const ScenarioError& error) {
    const std::string what = error.what();
    // An error of an included file names that file already.
    throw ScenarioError(what.rfind("scenario file '", 0) == 0 ? what : path + ": " + what);
  }
}

}  // namespace deck_sim
