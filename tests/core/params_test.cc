#include "advat/params.h"

#include <gtest/gtest.h>

#include "advat/error.h"

namespace advat {
namespace {

TEST(ParamSpec, ChecksTypeAndRange) {
  auto i = ParamSpec::Int("n", 3, 1, 10, "");
  EXPECT_EQ(i.check(ParamValue(int64_t{5})), "");
  EXPECT_NE(i.check(ParamValue(int64_t{11})), "");
  EXPECT_NE(i.check(ParamValue(2.5)), "");
  EXPECT_EQ(i.expected(), "an integer in [1, 10]");

  auto d = ParamSpec::Double("mu", 1.0, 0, 1e9, "");
  EXPECT_EQ(d.check(ParamValue(int64_t{2})), "") << "an integer is a valid number";
  EXPECT_NE(d.check(ParamValue(-0.5)), "");
  EXPECT_NE(d.check(ParamValue(std::string("abc"))), "");

  auto c = ParamSpec::Choice("map", "block", {"block", "maze"}, "");
  EXPECT_EQ(c.check(ParamValue(std::string("maze"))), "");
  EXPECT_NE(c.check(ParamValue(std::string("mase"))).find("did you mean 'maze'"),
            std::string::npos);
}

TEST(Params, DefaultsAndTypedGetters) {
  ParamSpecs specs = {ParamSpec::Int("n", 3, 1, 10, ""), ParamSpec::Double("x", 2, 0, 5, ""),
                      ParamSpec::Bool("b", true, ""), ParamSpec::String("s", "hi", "")};
  Params p = Params::defaults(specs, "test");
  EXPECT_EQ(p.get_int("n"), 3);
  EXPECT_DOUBLE_EQ(p.get_double("x"), 2.0);
  EXPECT_TRUE(p.get_bool("b"));
  EXPECT_EQ(p.get_string("s"), "hi");
  EXPECT_THROW(p.get_int("missing"), Error);
  EXPECT_THROW(p.get_bool("n"), Error);
}

TEST(Params, SetDefaultChangesOnlyThatSpec) {
  ParamSpecs specs = {ParamSpec::Double("rho_max", 6, 0, 100, ""),
                      ParamSpec::Double("xi", 0, 0, 100, "")};
  set_default(specs, "rho_max", 5.0);
  EXPECT_DOUBLE_EQ(Params::defaults(specs, "t").get_double("rho_max"), 5.0);
  EXPECT_DOUBLE_EQ(Params::defaults(specs, "t").get_double("xi"), 0.0);
  EXPECT_THROW(set_default(specs, "nope", 1.0), Error);
}

TEST(Params, ProfileDefaultsReplaceOnlyTheirOwnSpecs) {
  ParamSpecs specs = {ParamSpec::Int("lost_steps", 10, 1, 100, "").profile("code", int64_t{11}),
                      ParamSpec::Double("rho_max", 6, 0, 100, "")};
  EXPECT_EQ(Params::defaults(specs, "t").get_int("lost_steps"), 10);
  EXPECT_EQ(Params::defaults(specs, "t", "code").get_int("lost_steps"), 11);
  EXPECT_DOUBLE_EQ(Params::defaults(specs, "t", "code").get_double("rho_max"), 6.0);
  EXPECT_EQ(Params::defaults(specs, "t", "other").get_int("lost_steps"), 10);
  // A family default moves the plain default and keeps the profile's.
  set_default(specs, "lost_steps", int64_t{20});
  EXPECT_EQ(Params::defaults(specs, "t").get_int("lost_steps"), 20);
  EXPECT_EQ(Params::defaults(specs, "t", "code").get_int("lost_steps"), 11);
  clear_profile_defaults(specs, "lost_steps");
  EXPECT_EQ(Params::defaults(specs, "t", "code").get_int("lost_steps"), 20);
  EXPECT_THROW(clear_profile_defaults(specs, "nope"), Error);
}

TEST(EscapeControl, WritesControlCharactersAsHex) {
  EXPECT_EQ(escape_control("plain 'text' \\ caf\xc3\xa9"), "plain 'text' \\ caf\xc3\xa9");
  EXPECT_EQ(escape_control(std::string("a\x1d"
                                       "b")),
            "a\\x1db");
  EXPECT_EQ(escape_control("\x1b[2J\x1b]0;title\x07"), "\\x1b[2J\\x1b]0;title\\x07");
  EXPECT_EQ(escape_control(std::string("line\nnext\r\t\x7f\0", 13)),
            "line\\x0anext\\x0d\\x09\\x7f\\x00");
  // C1 controls in UTF-8 (U+009B is CSI on some terminals); other two-byte letters stay.
  EXPECT_EQ(escape_control("\xc2\x9b"
                           "31m \xc2\xa0"),
            "\\xc2\\x9b31m \xc2\xa0");
  EXPECT_EQ(escape_control("\xc2"), "\xc2");
}

TEST(EscapeControl, EveryErrorIsOnePrintableLine) {
  const Error e(std::string("key '\x1d' value '\x1b[31m'\nsecond line"));
  EXPECT_STREQ(e.what(), "key '\\x1d' value '\\x1b[31m'\\x0asecond line");
  // Escaping twice changes nothing: a message that quotes another stays as it was.
  EXPECT_EQ(Error(e.what()).what(), std::string(e.what()));
}

TEST(ClosestName, SuggestsTyposOnly) {
  EXPECT_EQ(closest_name("zeat", {"zeta", "mu", "nu"}), "zeta");
  EXPECT_EQ(closest_name("gridwrld", {"gridworld", "odeworld"}), "gridworld");
  EXPECT_EQ(closest_name("completely_different", {"zeta", "mu"}), "");
}

}  // namespace
}  // namespace advat
