// cli::Args, the command-line reader of every subcommand: values that start with '-',
// repeated options, positional arguments, and the exact error texts users see.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli.hpp"

using mapf::cli::Args;
using mapf::cli::UsageError;

namespace {

/// An Args declared like `mapf solve`'s (a few of its options), parsed from `words`.
Args parsed(const std::vector<std::string>& words) {
  Args args;
  args.option("--map", "-m");
  args.option("--agents", "-k");
  args.option("--time-limit", "-t");
  args.option("--param");
  args.option("--seed");
  args.option("--plan", "-o");
  args.flag("--stats-json");
  args.flag("--force");
  args.flag("--help", "-h");
  args.option("--map", "-m");  // declared twice (shared problem options): still one option
  std::vector<std::string> all = {"mapf", "solve"};
  all.insert(all.end(), words.begin(), words.end());
  std::vector<char*> argv;
  for (std::string& w : all) argv.push_back(w.data());
  args.parse(static_cast<int>(argv.size()), argv.data(), 2);
  return args;
}

/// The UsageError text for `words`.
std::string usageError(const std::vector<std::string>& words) {
  try {
    parsed(words);
  } catch (const UsageError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST(ToolArgs, LongShortAndInlineValues) {
  const Args a = parsed({"-m", "x.map", "--agents=12", "-t", "2.5", "--plan="});
  EXPECT_EQ(a.get("--map"), "x.map");
  EXPECT_EQ(a.intOr("--agents", 0), 12);
  EXPECT_EQ(a.doubleOr("--time-limit", 0), 2.5);
  EXPECT_TRUE(a.has("--plan"));
  EXPECT_EQ(a.get("--plan"), "");  // --plan= is an empty value, not the next word
  EXPECT_FALSE(a.has("--seed"));
  EXPECT_EQ(a.intOr("--seed", 7), 7);
  EXPECT_EQ(a.getOr("--seed", "none"), "none");
  EXPECT_FALSE(a.has("--help"));
  EXPECT_TRUE(parsed({"-h"}).has("--help"));
  EXPECT_TRUE(parsed({"--help"}).has("--help"));
}

TEST(ToolArgs, ValuesMayStartWithADash) {
  const Args a =
      parsed({"--seed", "-3", "-k", "-2", "--param", "x=-1", "-t", "-0.5", "-o", "--force"});
  EXPECT_EQ(a.intOr("--seed", 0), -3);
  EXPECT_EQ(a.intOr("--agents", 0), -2);  // the command, not the parser, rejects it
  EXPECT_EQ(a.get("--param"), "x=-1");
  EXPECT_EQ(a.doubleOr("--time-limit", 0), -0.5);
  EXPECT_EQ(a.get("--plan"), "--force");  // an option takes the next word, whatever it is
  EXPECT_FALSE(a.has("--force"));
  EXPECT_EQ(parsed({"--param=k=-2"}).get("--param"), "k=-2");
}

TEST(ToolArgs, RepeatedOptionsKeepEveryValueInOrder) {
  const Args a = parsed({"--param", "a=1", "-k", "3", "--param=b=2", "--param", "a=3", "-k", "5",
                         "--force", "--force"});
  EXPECT_EQ(a.all("--param"), (std::vector<std::string>{"a=1", "b=2", "a=3"}));
  EXPECT_EQ(a.get("--param"), "a=3");  // the last one wins where one value is read
  EXPECT_EQ(a.intOr("--agents", 0), 5);
  EXPECT_TRUE(a.has("--force"));
  EXPECT_EQ(a.all("--force").size(), 2u);
  EXPECT_TRUE(a.all("--map").empty());
}

TEST(ToolArgs, PositionalArguments) {
  const Args a = parsed({"first", "-m", "x.map", "-5", "-", "--", "--force", "-m", "last"});
  EXPECT_EQ(a.positional(), (std::vector<std::string>{"first", "-5", "-", "--force", "-m", "last"}));
  EXPECT_EQ(a.get("--map"), "x.map");
  EXPECT_FALSE(a.has("--force"));  // after "--" every word is positional
  EXPECT_TRUE(parsed({}).positional().empty());
}

TEST(ToolArgs, UnknownOptions) {
  EXPECT_EQ(usageError({"--mapp", "x.map"}), "unknown option '--mapp' (see --help)");
  EXPECT_EQ(usageError({"--mapp=x.map"}), "unknown option '--mapp=x.map' (see --help)");
  EXPECT_EQ(usageError({"-m", "x", "-x"}), "unknown option '-x' (see --help)");
  EXPECT_EQ(usageError({"--json"}), "unknown option '--json' (see --help)");
  // The first wrong word is the one reported.
  EXPECT_EQ(usageError({"--bogus", "--force=1", "--other"}), "unknown option '--bogus' (see --help)");
  EXPECT_EQ(usageError({"--force=1", "--bogus"}), "option --force takes no value");
  EXPECT_EQ(usageError({"--bogus", "--map"}), "unknown option '--bogus' (see --help)");
}

TEST(ToolArgs, MissingValuesAndSwitchesGivenValues) {
  EXPECT_EQ(usageError({"--map"}), "option --map needs a value");
  EXPECT_EQ(usageError({"-k", "2", "-m"}), "option --map needs a value");
  EXPECT_EQ(usageError({"--stats-json=yes"}), "option --stats-json takes no value");
  EXPECT_EQ(usageError({"-m", "x", "--force=no"}), "option --force takes no value");
}

TEST(ToolArgs, NumbersThatAreNot) {
  const Args a = parsed({"-k", "2x", "-t", "fast", "--seed", "99999999999"});
  const auto message = [](auto f) {
    try {
      f();
    } catch (const UsageError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message([&] { a.intOr("--agents", 0); }), "option --agents needs an integer, not '2x'");
  EXPECT_EQ(message([&] { a.doubleOr("--time-limit", 0); }),
            "option --time-limit needs a number, not 'fast'");
  EXPECT_EQ(message([&] { a.intOr("--seed", 0); }),
            "option --seed needs an integer, not '99999999999'");
}
