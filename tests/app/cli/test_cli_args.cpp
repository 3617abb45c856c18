// app::Args over CLI11: values against their definitions (app/cli/options.h), the messages of
// what is refused, both value spellings, switches, positionals and --help.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/options.h"

namespace app {
namespace {

std::vector<OptionDef> test_options() {
  return {opt::dataroot, opt::threads, opt::split, opt::quiet,
          real_option("prob", "P", "a probability", 0, 1, false, true),
          text_option("title", "TEXT", "a title")};
}

Args parse(std::vector<std::string> v, std::string positional = "") {
  std::vector<char*> argv;
  for (auto& s : v) argv.push_back(s.data());
  return Args(static_cast<int>(argv.size()), argv.data(), "usage: test [options]\n", test_options(), positional);
}

// The UsageError message of parsing `v`, or "" when it parses.
std::string error_of(std::vector<std::string> v, std::string positional = "") {
  try {
    parse(std::move(v), std::move(positional));
  } catch (const UsageError& e) {
    return e.what();
  }
  return "";
}

TEST(CliArgs, BothValueSpellingsAndSwitches) {
  const Args a = parse({"--dataroot", "/d", "--threads=4", "--split", "train", "--quiet", "--prob=0.5"});
  EXPECT_EQ(a.required("dataroot"), "/d");
  EXPECT_EQ(a.get_int("threads", 1), 4);
  EXPECT_EQ(a.get("split", "val"), "train");
  EXPECT_TRUE(a.has("quiet"));
  EXPECT_DOUBLE_EQ(a.get_double("prob", 0), 0.5);
  EXPECT_FALSE(a.has("title"));
  EXPECT_EQ(a.get("title", "none"), "none");
  EXPECT_EQ(a.get_int("threads", 1), 4);
  EXPECT_FALSE(parse({}).has("quiet"));
  EXPECT_EQ(parse({}).get_int("threads", 2), 2);
  // A repeated flag: the last value counts.
  EXPECT_EQ(parse({"--threads", "3", "--threads", "5"}).get_int("threads", 1), 5);
  // A value may look like a flag or a negative number; it is still the value.
  EXPECT_EQ(parse({"--title", "--quiet"}).get("title", ""), "--quiet");
  EXPECT_FALSE(parse({"--title", "--quiet"}).has("quiet"));
}

TEST(CliArgs, UnknownFlagIsNamed) {
  EXPECT_EQ(error_of({"--frobnicate", "1"}), "unknown option --frobnicate");
  EXPECT_EQ(error_of({"--dataroot", "/d", "--frob=2"}), "unknown option --frob");
}

TEST(CliArgs, NumberOutOfRangeNamesFlagAndRange) {
  EXPECT_EQ(error_of({"--threads", "0"}), "--threads: expected an integer in 1..1024, got '0'");
  EXPECT_EQ(error_of({"--threads=2000"}), "--threads: expected an integer in 1..1024, got '2000'");
  EXPECT_EQ(error_of({"--prob", "1"}), "--prob: expected a number in [0, 1), got '1'");
  EXPECT_EQ(error_of({"--prob", "-0.1"}), "--prob: expected a number in [0, 1), got '-0.1'");
  EXPECT_EQ(error_of({"--prob", "0"}), "");
}

TEST(CliArgs, NonNumbersAreRefused) {
  EXPECT_EQ(error_of({"--threads", "four"}), "--threads: expected an integer in 1..1024, got 'four'");
  EXPECT_EQ(error_of({"--threads", "2.5"}), "--threads: expected an integer in 1..1024, got '2.5'");
  EXPECT_EQ(error_of({"--threads", "99999999999999999999"}),
            "--threads: expected an integer in 1..1024, got '99999999999999999999'");
  for (const char* bad : {"nan", "inf", "1e999", "0.5x", ""})
    EXPECT_EQ(error_of({"--prob", bad}), std::string("--prob: expected a number in [0, 1), got '") + bad + "'");
}

TEST(CliArgs, ChoiceNotInTheList) {
  EXPECT_EQ(error_of({"--split", "test"}), "--split: expected val, train or all, got 'test'");
  EXPECT_EQ(error_of({"--split", "all"}), "");
}

TEST(CliArgs, MissingValuesAndEmptyPaths) {
  EXPECT_EQ(error_of({"--dataroot"}), "--dataroot needs a value");
  EXPECT_EQ(error_of({"--quiet", "--threads"}), "--threads needs a value");
  EXPECT_EQ(error_of({"--dataroot", ""}), "--dataroot: expected a path, got ''");
  try {
    parse({}).required("dataroot");
    FAIL() << "required() of an absent flag returned";
  } catch (const UsageError& e) {
    EXPECT_STREQ(e.what(), "missing --dataroot");
  }
}

TEST(CliArgs, PositionalsOnlyWhereTheCommandTakesThem) {
  EXPECT_EQ(error_of({"stray"}), "unexpected argument 'stray'");
  EXPECT_EQ(error_of({"--quiet", "stray"}), "unexpected argument 'stray'");
  const Args a = parse({"a.json", "--quiet", "b.json"}, "SHARD");
  EXPECT_EQ(a.positional(), (std::vector<std::string>{"a.json", "b.json"}));
  EXPECT_TRUE(a.has("quiet"));
  EXPECT_EQ(error_of({"a.json", "--bogus", "1"}, "SHARD"), "unknown option --bogus");
}

TEST(CliArgs, HelpListsEveryFlagWithItsRange) {
  // --help is answered before any value is checked.
  const Args a = parse({"--threads", "0", "--help"});
  EXPECT_TRUE(a.help());
  EXPECT_TRUE(parse({"-h"}).help());
  EXPECT_FALSE(parse({}).help());
  const std::string& u = a.usage();
  EXPECT_EQ(u.rfind("usage: test [options]\n", 0), 0u);
  for (const auto& d : test_options()) EXPECT_NE(u.find("--" + d.name), std::string::npos) << d.name;
  EXPECT_NE(u.find("--threads N"), std::string::npos);
  EXPECT_NE(u.find("worker threads; an integer in 1..1024"), std::string::npos);
  EXPECT_NE(u.find("--split val|train|all"), std::string::npos);
  EXPECT_NE(u.find("--help"), std::string::npos);
}

TEST(CliArgs, AskingForAnUndefinedFlagIsAProgrammingError) {
  const Args a = parse({});
  EXPECT_THROW(a.has("nonesuch"), std::logic_error);
  EXPECT_THROW(a.get_int("split", 0), std::logic_error);  // a choice, not an integer
}

TEST(CliOptions, DerivedDefinitionsKeepKindAndRange) {
  const OptionDef d = opt::threads.with_help("other words").renamed("workers");
  EXPECT_EQ(d.name, "workers");
  EXPECT_EQ(d.help, "other words");
  EXPECT_EQ(d.expected(), opt::threads.expected());
  EXPECT_EQ(option_value_problem(d, "0"), option_value_problem(opt::threads, "0"));
  const OptionDef f = opt::format.with_choices({"nuscenes", "kitti"});
  EXPECT_EQ(option_value_problem(f, "pcd"), "expected nuscenes or kitti, got 'pcd'");
  EXPECT_EQ(option_value_problem(opt::format, "pcd"), "");
  EXPECT_EQ(opt::seed.expected(), "an integer >= 0");
}

}  // namespace
}  // namespace app
