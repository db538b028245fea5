// One list of a parameter set's fields, each with its name, a pointer to it, its unit, what it
// means and its bounds: the ROS loading, the validation and the tests of the shipped YAML file all
// read the same list, so that a field added to the struct is loaded, checked and documented in
// one place. The struct keeps the defaults (each written once, in its initialiser).
//
// Names nest with '.' ("kf1.sonar_sigma_m"): the ROS parameter is the name with '/' for '.'
// (~kf1/sonar_sigma_m), the YAML key the nested map kf1: {sonar_sigma_m: ...}.
//
// ParamVisitor is a typed visitor; visitFields(list, visitor) walks a list with it, so a list
// serves every visitor (the ROS loading of ros/field_loading_ros.h is one).
//
// ROS-free: std only.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace deck_landing {
namespace params {

/// Receives each field once, by its type. An enumeration is visited as its int (enumeration())
/// or by its name as text (choice()).
struct ParamVisitor {
  std::function<void(const std::string& name, int& value)> integer;
  std::function<void(const std::string& name, double& value)> real;
  std::function<void(const std::string& name, bool& value)> boolean;
  /// Strings and named choices; may be left empty by a visitor of a list without any.
  std::function<void(const std::string& name, std::string& value)> text;
  /// Seeds; may be left empty by a visitor of a list without any.
  std::function<void(const std::string& name, std::uint64_t& value)> unsigned_integer;
  /// Fixed-size vectors (`size` numbers at `values`); may be left empty by a visitor of a list
  /// without any.
  std::function<void(const std::string& name, double* values, int size)> vector;
};

/// What a number may be: finite (always) and within [low, high], low excluded when `low_open`,
/// high when `high_open`.
struct Bounds {
  double low = -INFINITY;
  double high = INFINITY;
  bool low_open = false;
  bool high_open = false;

  static Bounds finite() { return Bounds(); }
  static Bounds positive() { return Bounds{0.0, INFINITY, true}; }
  static Bounds nonNegative() { return Bounds{0.0, INFINITY, false}; }
  static Bounds atLeast(double low) { return Bounds{low, INFINITY, false}; }
  static Bounds within(double low, double high) { return Bounds{low, high, false}; }
  /// (low, high]
  static Bounds aboveUpTo(double low, double high) { return Bounds{low, high, true}; }
  /// [low, high)
  static Bounds fromBelow(double low, double high) { return Bounds{low, high, false, true}; }
  /// (low, high)
  static Bounds between(double low, double high) { return Bounds{low, high, true, true}; }

  bool contains(double value) const {
    return std::isfinite(value) && (low_open ? value > low : value >= low) &&
           (high_open ? value < high : value <= high);
  }
  /// "finite and positive", "finite and non-negative", "at least 1", "within [20, 1000]", ...
  std::string text() const {
    std::ostringstream out;
    if (low == 0.0 && high == INFINITY) {
      out << "finite and " << (low_open ? "positive" : "non-negative");
    } else if (low == -INFINITY && high == INFINITY) {
      out << "finite";
    } else if (high == INFINITY) {
      out << (low_open ? "above " : "at least ") << low;
    } else {
      out << "within " << (low_open ? "(" : "[") << low << ", " << high << (high_open ? ")" : "]");
    }
    return out.str();
  }
};

/// A field whose value is one of a few names (an enumeration, or a string with fixed choices).
struct Choice {
  std::vector<std::string> names;                    ///< the values allowed, in the file's spelling
  std::function<std::string()> get;                  ///< the field's value as one of `names`
  std::function<bool(const std::string& name)> set;  ///< false (and unchanged) for another name
};

/// One field of the list.
struct Field {
  enum class Type { kReal, kInteger, kBoolean, kText, kChoice, kUnsigned, kVector };

  std::string name;  ///< nested with '.', e.g. "kf1.sonar_sigma_m"
  Type type = Type::kReal;
  double* real = nullptr;
  int* integer = nullptr;  ///< kInteger, unless an enumeration's (then the two below)
  /// kInteger of an enumeration (enumeration()): its value as an int, and set from one.
  std::function<int()> get_integer;
  std::function<void(int)> set_integer;
  bool* boolean = nullptr;
  std::string* text = nullptr;                ///< kText: must not be empty
  std::uint64_t* unsigned_integer = nullptr;  ///< kUnsigned: any value (a seed)
  double* vector = nullptr;                   ///< kVector: `size` numbers, each within `bounds`
  int size = 0;
  Choice choice;
  const char* unit = "";  ///< "m", "rad", "px", "s", "Hz", "-" (none); "" for non-numbers
  const char* doc = "";   ///< what it is, in a few words
  Bounds bounds;          ///< numbers: what isValid() accepts (more checks may follow the list's)

  /// kInteger: the value, an enumeration's as its int.
  int integerValue() const { return integer ? *integer : get_integer(); }
  /// kInteger: sets the value, an enumeration's from its int.
  void setInteger(int value) const {
    if (integer)
      *integer = value;
    else
      set_integer(value);
  }

  /// "<name> must be <what>" when the value is not acceptable; empty when it is.
  std::string problem() const {
    switch (type) {
      case Type::kReal:
        return bounds.contains(*real) ? "" : name + " must be " + bounds.text();
      case Type::kInteger:
        return bounds.contains(integerValue()) ? "" : name + " must be " + bounds.text();
      case Type::kText:
        return text->empty() ? name + " must not be empty" : "";
      case Type::kChoice:
        return choice.set(choice.get()) ? "" : name + " must be " + choiceText();
      case Type::kVector:
        for (int i = 0; i < size; ++i) {
          if (!bounds.contains(vector[i]))
            return name + " must be " + std::to_string(size) + " numbers, each " + bounds.text();
        }
        break;
      case Type::kBoolean:
      case Type::kUnsigned:
        break;
    }
    return "";
  }
  /// "\"exact\" or \"paper\"".
  std::string choiceText() const {
    std::string out;
    for (std::size_t i = 0; i < choice.names.size(); ++i)
      out += (i == 0                         ? ""
              : i + 1 == choice.names.size() ? " or "
                                             : ", ") +
             ("\"" + choice.names[i] + "\"");
    return out;
  }
};

using FieldList = std::vector<Field>;

/// A real field `value` in [bounds]; `unit` as in the field's name suffix ("m", "rad/s", ...).
inline Field real(const std::string& name, double& value, const char* unit, Bounds bounds,
                  const char* doc) {
  Field f;
  f.name = name;
  f.type = Field::Type::kReal;
  f.real = &value;
  f.unit = unit;
  f.bounds = bounds;
  f.doc = doc;
  return f;
}

inline Field integer(const std::string& name, int& value, const char* unit, Bounds bounds,
                     const char* doc) {
  Field f;
  f.name = name;
  f.type = Field::Type::kInteger;
  f.integer = &value;
  f.unit = unit;
  f.bounds = bounds;
  f.doc = doc;
  return f;
}

inline Field boolean(const std::string& name, bool& value, const char* doc) {
  Field f;
  f.name = name;
  f.type = Field::Type::kBoolean;
  f.boolean = &value;
  f.doc = doc;
  return f;
}

/// An enumeration `value` of type T (int underneath) that files and dynamic_reconfigure give as
/// its number: an integer field within `bounds` (the numbers of its values; unit "-").
template <typename T>
Field enumeration(const std::string& name, T& value, Bounds bounds, const char* doc) {
  static_assert(std::is_enum<T>::value, "enumeration() is for an enum; integer() for an int");
  Field f;
  f.name = name;
  f.type = Field::Type::kInteger;
  T* target = &value;
  f.get_integer = [target] { return static_cast<int>(*target); };
  f.set_integer = [target](int number) { *target = static_cast<T>(number); };
  f.unit = "-";
  f.bounds = bounds;
  f.doc = doc;
  return f;
}

/// An unsigned 64-bit integer (a seed), any value.
inline Field unsignedInteger(const std::string& name, std::uint64_t& value, const char* doc) {
  Field f;
  f.name = name;
  f.type = Field::Type::kUnsigned;
  f.unsigned_integer = &value;
  f.unit = "-";
  f.doc = doc;
  return f;
}

/// `size` numbers at `values` (an Eigen vector's data()), each within `bounds`.
inline Field vector(const std::string& name, double* values, int size, const char* unit,
                    Bounds bounds, const char* doc) {
  Field f;
  f.name = name;
  f.type = Field::Type::kVector;
  f.vector = values;
  f.size = size;
  f.unit = unit;
  f.bounds = bounds;
  f.doc = doc;
  return f;
}

/// A string that must not be empty.
inline Field text(const std::string& name, std::string& value, const char* doc) {
  Field f;
  f.name = name;
  f.type = Field::Type::kText;
  f.text = &value;
  f.doc = doc;
  return f;
}

/// A field `value` of type T (an enumeration, or std::string) taking the values of `choices`, each
/// with its name.
template <typename T>
Field choice(const std::string& name, T& value, std::vector<std::pair<std::string, T>> choices,
             const char* doc) {
  Field f;
  f.name = name;
  f.type = Field::Type::kChoice;
  f.doc = doc;
  for (const auto& c : choices)
    f.choice.names.push_back(c.first);
  T* target = &value;
  f.choice.get = [target, choices] {
    for (const auto& c : choices)
      if (c.second == *target)
        return c.first;
    return std::string();  // a value without a name: problem() reports it
  };
  f.choice.set = [target, choices](const std::string& chosen) {
    for (const auto& c : choices) {
      if (c.first == chosen) {
        *target = c.second;
        return true;
      }
    }
    return false;
  };
  return f;
}

/// "<prefix>_<name>", or `name` alone when `prefix` is empty: how a part's field list names its
/// fields inside a larger flat set's (config/controllers.yaml, config/mission.yaml).
inline std::string prefixed(const std::string& prefix, const char* name) {
  return prefix.empty() ? std::string(name) : prefix + "_" + name;
}

/// `list` with `more` appended.
inline FieldList& append(FieldList& list, FieldList more) {
  list.insert(list.end(), std::make_move_iterator(more.begin()),
              std::make_move_iterator(more.end()));
  return list;
}

/// True when every field is within its bounds; otherwise false and `why` (when given) is the
/// first problem, "<name> must be ...".
inline bool checkFields(const FieldList& list, std::string* why) {
  for (const Field& field : list) {
    const std::string problem = field.problem();
    if (!problem.empty()) {
      if (why)
        *why = problem;
      return false;
    }
  }
  return true;
}

/// Calls `visit` with each field of `list`, by its type; a choice goes to `visit.text` by its name
/// and is set from the name the visitor leaves (an unknown one leaves the field unchanged: the
/// visitor checks Field::choice.names itself when it reads names from outside). A list with seeds
/// or vectors needs a visitor that has `unsigned_integer` or `vector` (std::logic_error otherwise).
inline void visitFields(const FieldList& list, const ParamVisitor& visit) {
  for (const Field& field : list) {
    switch (field.type) {
      case Field::Type::kReal:
        visit.real(field.name, *field.real);
        break;
      case Field::Type::kInteger: {
        int value = field.integerValue();
        visit.integer(field.name, value);
        field.setInteger(value);
        break;
      }
      case Field::Type::kBoolean:
        visit.boolean(field.name, *field.boolean);
        break;
      case Field::Type::kText:
        visit.text(field.name, *field.text);
        break;
      case Field::Type::kChoice: {
        std::string name = field.choice.get();
        visit.text(field.name, name);
        field.choice.set(name);
        break;
      }
      case Field::Type::kUnsigned:
        if (!visit.unsigned_integer)
          throw std::logic_error("visitFields: no visitor for the seed " + field.name);
        visit.unsigned_integer(field.name, *field.unsigned_integer);
        break;
      case Field::Type::kVector:
        if (!visit.vector)
          throw std::logic_error("visitFields: no visitor for the vector " + field.name);
        visit.vector(field.name, field.vector, field.size);
        break;
    }
  }
}

}  // namespace params
}  // namespace deck_landing
