// The estimator's one field list (estimation::fieldList for the core, fieldList for the wrapper):
// config/estimator.yaml holds exactly its fields, each with the struct's default, and every bound
// in it is what isValid() checks, naming the field. No roscore: the lists are plain data.
#include <cmath>
#include <map>
#include <set>
#include <string>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "../common/field_yaml_checks.h"
#include "deck_landing/estimation/estimator.h"
#include "deck_landing/estimation/estimator_ros.h"

namespace de = deck_landing::estimation;
namespace dp = deck_landing::params;
namespace field_yaml = deck_landing::field_yaml;
using Type = dp::Field::Type;

namespace {

const std::string kConfig = DECK_LANDING_CONFIG_DIR;

}  // namespace

TEST(EstimatorConfig, TheFileHoldsExactlyTheFieldsWithTheirDefaults) {
  de::EstimatorParams core;
  deck_landing::EstimatorRosParams wrapper;
  dp::FieldList list = de::fieldList(core);
  dp::append(list, deck_landing::fieldList(wrapper));
  const std::set<std::string> names = field_yaml::expectHoldsExactly(
      field_yaml::loadLeaves(kConfig + "/estimator.yaml"), list, {}, "estimator.yaml");
  EXPECT_GT(names.size(), 50u);  // the list was read, not an empty one
}

TEST(EstimatorConfig, EveryFieldHasAUnitOrIsNoNumber) {
  de::EstimatorParams core;
  deck_landing::EstimatorRosParams wrapper;
  dp::FieldList list = de::fieldList(core);
  dp::append(list, deck_landing::fieldList(wrapper));
  for (const dp::Field& field : list) {
    const bool number = field.type == Type::kReal || field.type == Type::kInteger;
    EXPECT_EQ(std::string(field.unit).empty(), !number) << field.name;
    EXPECT_FALSE(std::string(field.doc).empty()) << field.name;
  }
}

// Each number set outside its bounds (NaN for a real, one below the lowest for an integer) makes
// isValid() false, naming that field: the list's bounds are the validation.
TEST(EstimatorConfig, EachBoundIsCheckedAndNamesItsField) {
  const de::EstimatorParams defaults;
  std::string why;
  ASSERT_TRUE(defaults.isValid(&why)) << why;
  int checked = 0;
  const std::size_t count = [] {
    de::EstimatorParams p;
    return de::fieldList(p).size();
  }();
  for (std::size_t i = 0; i < count; ++i) {
    de::EstimatorParams p = defaults;
    const dp::Field field = de::fieldList(p)[i];
    if (field.type == Type::kReal) {
      *field.real = NAN;
    } else if (field.type == Type::kInteger) {
      *field.integer =
          std::isfinite(field.bounds.low) ? static_cast<int>(field.bounds.low) - 1 : -1;
    } else {
      continue;
    }
    ++checked;
    EXPECT_FALSE(p.isValid(&why)) << field.name;
    EXPECT_EQ(why.rfind(field.name + " ", 0), 0u) << field.name << ": " << why;
    EXPECT_THROW(de::Estimator{p}, std::invalid_argument) << field.name;
  }
  EXPECT_EQ(checked, static_cast<int>(count) - 1);  // all but approach_model
}

// Just beyond a finite bound is invalid, on it (when closed) valid: isValid() applies the list's
// bounds as they are written, positive as positive and non-negative as non-negative.
TEST(EstimatorConfig, EachFiniteBoundIsExact) {
  const de::EstimatorParams defaults;
  std::string why;
  int checked = 0;
  const std::size_t count = [] {
    de::EstimatorParams p;
    return de::fieldList(p).size();
  }();
  for (std::size_t i = 0; i < count; ++i) {
    for (const bool beyond : {true, false}) {
      de::EstimatorParams p = defaults;
      const dp::Field field = de::fieldList(p)[i];
      const double low = field.bounds.low;
      if (!std::isfinite(low) || (field.type != Type::kReal && field.type != Type::kInteger))
        continue;
      if (!beyond && field.bounds.low_open)
        continue;
      double value = low;
      if (beyond)
        value = field.type == Type::kReal
                    ? (field.bounds.low_open ? low : std::nextafter(low, -1e9))
                    : low - 1.0;
      if (field.type == Type::kReal)
        *field.real = value;
      else
        *field.integer = static_cast<int>(value);
      ++checked;
      EXPECT_EQ(p.isValid(&why), !beyond) << field.name << " = " << value << ": " << why;
      if (beyond)
        EXPECT_EQ(why.rfind(field.name + " ", 0), 0u) << why;
    }
  }
  EXPECT_GT(checked, 40);
}

TEST(EstimatorConfig, AChoiceTakesOnlyItsNames) {
  de::EstimatorParams p;
  const dp::FieldList list = de::fieldList(p);
  const dp::Field& model = list.front();
  ASSERT_EQ(model.name, "approach_model");
  EXPECT_EQ(model.choiceText(), "\"exact\" or \"paper\"");
  EXPECT_EQ(model.choice.get(), "exact");
  EXPECT_TRUE(model.choice.set("paper"));
  EXPECT_EQ(p.approach_model, de::ApproachModel::kPaper);
  EXPECT_FALSE(model.choice.set("guess"));
  EXPECT_EQ(p.approach_model, de::ApproachModel::kPaper);

  deck_landing::EstimatorRosParams r;
  dp::FieldList wrapper = deck_landing::fieldList(r);
  r.imu_world_frame = "up";
  r.frame_id.clear();
  std::set<std::string> problems;
  for (const dp::Field& field : wrapper)
    if (!field.problem().empty())
      problems.insert(field.problem());
  EXPECT_EQ(problems, (std::set<std::string>{"imu_world_frame must be \"enu\" or \"ned\"",
                                             "frame_id must not be empty"}));
  r = deck_landing::EstimatorRosParams();
  r.publish_rate_hz = 5.0;
  EXPECT_EQ(wrapper.front().problem(), "publish_rate_hz must be within [20, 1000]");
}

// The visitor the detectors' lists take walks this list too: every field once, by its type.
TEST(EstimatorConfig, TheDetectorsVisitorWalksTheList) {
  de::EstimatorParams p;
  std::map<std::string, int> seen;
  dp::ParamVisitor visit;
  visit.real = [&](const std::string& name, double& value) {
    ++seen[name];
    if (name == "kf1.sonar_sigma_m")
      value = 0.5;
  };
  visit.integer = [&](const std::string& name, int&) { ++seen[name]; };
  visit.boolean = [&](const std::string& name, bool&) { ++seen[name]; };
  visit.text = [&](const std::string& name, std::string& value) {
    ++seen[name];
    if (name == "approach_model")
      value = "paper";
  };
  const dp::FieldList list = de::fieldList(p);
  dp::visitFields(list, visit);
  EXPECT_EQ(seen.size(), list.size());
  for (const auto& entry : seen)
    EXPECT_EQ(entry.second, 1) << entry.first;
  EXPECT_EQ(p.kf1.sonar_sigma_m, 0.5);
  EXPECT_EQ(p.approach_model, de::ApproachModel::kPaper);
}
