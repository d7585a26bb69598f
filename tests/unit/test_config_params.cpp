// The params headers (software/config/params/*.hpp): every field of each section's parameter
// struct has exactly one declaration (or is the flag of one), each declaration a key name and a
// description, and the key table is those declarations, section by section in their order.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include "config/config.hpp"

namespace demvp {
namespace {

// The number of fields of an aggregate of scalars and enums: the most initialisers S{...} takes.
struct AnyField {
  template <class T>
  constexpr operator T() const {
    return T{};
  }
};
template <class S, class... A>
constexpr auto takes(int) -> decltype(S{A{}...}, true) {
  return true;
}
template <class S, class... A>
constexpr bool takes(...) {
  return false;
}
template <class S, class... A>
constexpr size_t field_count() {
  if constexpr (takes<S, A..., AnyField>(0))
    return field_count<S, A..., AnyField>();
  else
    return sizeof...(A);
}

static_assert(field_count<SramConfig>() == 4, "the field count itself");

// Byte offset in S of the field a declaration reaches.
template <class S>
size_t offset_of(const Param<S>& p, S& s, bool flag) {
  const auto* base = reinterpret_cast<const unsigned char*>(&s);
  if (flag) return static_cast<size_t>(reinterpret_cast<unsigned char*>(p.flag(s)) - base);
  if (p.addr) return static_cast<size_t>(static_cast<unsigned char*>(p.addr(s)) - base);
  // An enum: the first byte that changes when the word does.
  unsigned char before[sizeof(S)];
  std::memcpy(before, &s, sizeof(S));
  p.set_word(s, p.get_word(s) == 0 ? 1 : 0);
  size_t at = sizeof(S);
  for (size_t i = 0; i < sizeof(S); ++i)
    if (before[i] != base[i]) {
      at = i;
      break;
    }
  std::memcpy(&s, before, sizeof(S));
  return at;
}

// One section's checks; appends its keys ("section.name") to `keys` in table order.
template <class S, size_t N>
void check_section(const char* section, const Param<S> (&params)[N],
                   std::vector<std::string>& keys) {
  SCOPED_TRACE(section);
  S s{};
  std::set<size_t> fields;
  std::set<std::string> names;
  size_t flags = 0;
  for (const Param<S>& p : params) {
    ASSERT_NE(p.name, nullptr);
    SCOPED_TRACE(p.name);
    EXPECT_GT(std::strlen(p.name), 0u);
    EXPECT_TRUE(names.insert(p.name).second) << "two declarations of one key";
    ASSERT_NE(p.unit, nullptr);
    ASSERT_NE(p.description, nullptr);
    EXPECT_GT(std::strlen(p.description), 10u) << "a key without a description";
    EXPECT_TRUE(p.addr || (p.get_word && p.set_word)) << "a key that reaches no field";
    EXPECT_TRUE(fields.insert(offset_of(p, s, false)).second) << "two keys of one field";
    if (p.flag) {
      ++flags;
      EXPECT_TRUE(fields.insert(offset_of(p, s, true)).second) << "a flag of two keys";
    }
    if (p.kind == ParamKind::word || p.kind == ParamKind::number_or_word) {
      EXPECT_TRUE(p.words && *p.words) << "a key of words without its words";
    }
    keys.push_back(std::string(section) + "." + p.name);
  }
  EXPECT_EQ(N + flags, field_count<S>()) << "a field of " << section << " without a declaration";
  EXPECT_EQ(fields.size(), field_count<S>());
}

TEST(ConfigParams, EveryFieldDeclaredOnceWithADescription) {
  std::vector<std::string> keys;
  check_section("scenario", kScenarioParams, keys);
  check_section("physics", kPhysicsParams, keys);
  check_section("fpga", kFpgaParams, keys);
  check_section("sram", kSramParams, keys);
  check_section("pci", kPciParams, keys);
  check_section("platform", kPlatformParams, keys);
  check_section("host", kHostParams, keys);
  check_section("run", kRunParams, keys);
  EXPECT_EQ(keys, config_keys()) << "the key table is the params tables, in section order";
}

// A declaration reads and writes its field in the section of the whole configuration.
TEST(ConfigParams, KeysReachTheirFields) {
  Config cfg;
  set_key(cfg, "sram.access_ns", "12.5", "test");
  set_key(cfg, "fpga.schedule", "dataflow", "test");
  set_key(cfg, "physics.kn", "1e6", "test");
  set_key(cfg, "pci.burst_bytes", "256", "test");
  EXPECT_EQ(cfg.sram.access_ns, 12.5);
  EXPECT_EQ(cfg.fpga.schedule, Schedule::dataflow);
  EXPECT_EQ(cfg.physics.kn, 1e6);
  EXPECT_FALSE(cfg.physics.kn_is_max);
  EXPECT_EQ(cfg.pci.burst_bytes, 256);
  EXPECT_EQ(key_value(cfg, "sram.access_ns"), "12.5");
  EXPECT_EQ(key_value(cfg, "fpga.schedule"), "dataflow");
  set_key(cfg, "physics.kn", "max", "test");
  EXPECT_TRUE(cfg.physics.kn_is_max);
  EXPECT_EQ(key_value(cfg, "physics.kn"), "max");
}

}  // namespace
}  // namespace demvp
