// Trace regression: every shipped session, in physics and open loop, against its golden trace
// and footsteps (tests/golden/sessions/, regenerated on purpose by scripts/golden.sh), with
// walksim diff; and walksim diff itself, which must catch a one-tick, one-column change.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli_helpers.h"

namespace {

namespace fs = std::filesystem;
using walksim_test::kSrc;
using walksim_test::run;
using walksim_test::tempDir;

std::string output(const std::string& args) { return walksim_test::runCapturing(args, true).second; }

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, TheSessionWalksAsItsGoldenTraceSays) {
  const std::string name = GetParam();  // SESSION-MODE
  const bool open = name.size() > 10 && name.compare(name.size() - 10, 10, "-open-loop") == 0;
  const std::string session = name.substr(0, name.size() - (open ? 10 : 8));
  const fs::path dir = tempDir(name);
  const int rc = run("run " + kSrc + "/assets/sessions/" + session + ".yaml --trace-rate 10 --no-plots --quiet" +
                     (open ? " --no-physics" : "") + " --out " + dir.string());
  EXPECT_TRUE(rc == 0 || rc == 3) << rc;
  const fs::path golden = kSrc + "/tests/golden/sessions/" + name;
  EXPECT_EQ(run("diff " + dir.string() + " " + golden.string()), 0) << output("diff " + dir.string() + " " + golden.string());
  fs::remove_all(dir);
}

std::vector<std::string> goldens() {
  std::vector<std::string> v;
  for (const auto& e : fs::directory_iterator(kSrc + "/tests/golden/sessions")) v.push_back(e.path().filename().string());
  std::sort(v.begin(), v.end());
  return v;
}

INSTANTIATE_TEST_SUITE_P(EveryShippedSession, Golden, ::testing::ValuesIn(goldens()),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

TEST(Golden, EveryShippedSessionHasBothGoldens) {
  for (const auto& e : fs::directory_iterator(kSrc + "/assets/sessions")) {
    const std::string s = e.path().stem().string();
    EXPECT_TRUE(fs::exists(kSrc + "/tests/golden/sessions/" + s + "-physics/trace.csv")) << s;
    EXPECT_TRUE(fs::exists(kSrc + "/tests/golden/sessions/" + s + "-open-loop/footsteps.csv")) << s;
  }
}

TEST(Diff, CatchesAOneTickOneColumnChangeAndSaysWhere) {
  const fs::path dir = tempDir("diff");
  const fs::path golden = kSrc + "/tests/golden/sessions/paper-fig3-physics";
  fs::create_directories(dir / "a");
  fs::copy(golden, dir / "a");
  // one field of one row changed by 1e-6: row 51 (t = 5.0), column com_y
  std::ifstream in(golden / "trace.csv");
  std::ofstream out(dir / "a" / "trace.csv");
  int row = 0;
  for (std::string line; std::getline(in, line); ++row) {
    if (row == 51) {
      std::vector<std::string> f;
      std::stringstream ss(line);
      for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", std::stod(f[6]) + 1e-6);  // com_y
      f[6] = buf;
      line.clear();
      for (size_t k = 0; k < f.size(); ++k) line += (k ? "," : "") + f[k];
    }
    out << line << "\n";
  }
  out.close();
  EXPECT_EQ(run("diff " + golden.string() + " " + golden.string()), 0);
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string()), 1);
  const nlohmann::json j = nlohmann::json::parse(output("diff --json " + (dir / "a").string() + " " + golden.string()));
  EXPECT_FALSE(j["ok"].get<bool>());
  EXPECT_EQ(j["first"]["column"], "com_y");
  EXPECT_NEAR(j["first"]["t"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(j["columns"]["com_y"]["max"].get<double>(), 1e-6, 1e-8);
  EXPECT_EQ(j["columns"]["com_x"]["max"], 0.0);
  // within a looser tolerance for that column, or only other columns compared: the same
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string() + " --tol com_y=1e-5"), 0);
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string() + " --tol 'com_*=1e-5'"), 0);
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string() + " --columns com_x,cop_y"), 0);
  const std::string text = output("diff " + (dir / "a").string() + " " + golden.string());
  EXPECT_NE(text.find("first past tolerance: t = 5, com_y"), std::string::npos) << text;
  EXPECT_NE(text.find("DIFFERENT"), std::string::npos);
  // bad input: 2
  EXPECT_EQ(run("diff " + (dir / "a").string() + " /nonexistent"), 2);
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string() + " --tol com_y"), 2);
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string() + " --columns bogus"), 2);
  fs::remove_all(dir);
}

void copyButLastLine(const fs::path& from, const fs::path& to) {
  std::ifstream in(from);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  std::ofstream out(to);
  for (size_t k = 0; k + 1 < lines.size(); ++k) out << lines[k] << "\n";
}

TEST(Diff, ARunThatEndsEarlierOrStepsDifferentlyIsDifferent) {
  const fs::path dir = tempDir("diff-end");
  const fs::path golden = kSrc + "/tests/golden/sessions/paper-fig4-slow-open-loop";
  fs::create_directories(dir / "a");
  fs::copy(golden, dir / "a");
  copyButLastLine(golden / "trace.csv", dir / "a" / "trace.csv");  // the last row gone: it ends apart
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string()), 1);
  fs::copy_file(golden / "trace.csv", dir / "a" / "trace.csv", fs::copy_options::overwrite_existing);
  copyButLastLine(golden / "footsteps.csv", dir / "a" / "footsteps.csv");  // one footstep fewer
  EXPECT_EQ(run("diff " + (dir / "a").string() + " " + golden.string()), 1);
  fs::remove_all(dir);
}

}  // namespace
