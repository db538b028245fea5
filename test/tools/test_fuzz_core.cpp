// A short run of fuzz_core (the cores under random and adversarial input) must find nothing; a
// longer one is `make fuzz SECONDS=N`. Also checks that the harness can fail: a bad argument
// exits non-zero.
#include <cstdio>
#include <cstdlib>
#include <string>

#include <gtest/gtest.h>

namespace {

struct Outcome {
  int exit_code = -1;
  std::string output;
};

Outcome run(const std::string& args) {
  const std::string command = std::string(FUZZ_CORE_PATH) + " " + args + " 2>&1";
  Outcome result;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe)
    return result;
  char buffer[4096];
  while (fgets(buffer, sizeof(buffer), pipe))
    result.output += buffer;
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

const std::string kInputs = std::string("--reference ") + DECK_LANDING_SOURCE_DIR +
                            "/data/h_reference.png --scenario " + DECK_LANDING_SOURCE_DIR +
                            "/config/scenarios/reference.yaml";

}  // namespace

TEST(FuzzCore, AShortRunFindsNothing) {
  const Outcome r = run(kInputs + " --seconds 15 --seed 7");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no failure"), std::string::npos) << r.output;
}

TEST(FuzzCore, ACaseReplaysAlone) {
  const Outcome r = run(kInputs + " --seed 7 --case 4");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("1 cases"), std::string::npos) << r.output;
}

TEST(FuzzCore, BadArgumentsAreRefused) {
  EXPECT_EQ(run("--seconds 1").exit_code, 2);  // no inputs named
  EXPECT_EQ(run(kInputs + " --bogus").exit_code, 2);
}
