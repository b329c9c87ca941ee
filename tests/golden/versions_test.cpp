// golden/src/versions.cpp: VERSIONS files, their comparison, and SHA-256.
#include "dvp/golden/versions.hpp"

#include <gtest/gtest.h>

#include "dvp/base/error.hpp"
#include "png_fixtures.hpp"

namespace dvp::golden {
namespace {

TEST(Sha256, MatchesFips180Vectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
  // 55, 56 and 64 bytes: the padding boundaries.
  EXPECT_EQ(sha256_hex(std::string(55, 'x')).size(), 64u);
  EXPECT_NE(sha256_hex(std::string(55, 'x')), sha256_hex(std::string(56, 'x')));
}

TEST(Sha256, HashesFiles) {
  dvp::test::TempDir dir;
  dvp::test::write_bytes(dir.path() / "f", "abc");
  EXPECT_EQ(sha256_file(dir.path() / "f"), sha256_hex("abc"));
  EXPECT_THROW((void)sha256_file(dir.path() / "missing"), InputError);
}

TEST(Versions, RoundTripAndDifferences) {
  dvp::test::TempDir dir;
  const Versions v = {{"cairo", "1.16.0"}, {"font_sha256", "ab\"cd"}, {"mesa", "22.3.6"}};
  write_versions(v, dir.path() / "VERSIONS");
  EXPECT_EQ(read_versions(dir.path() / "VERSIONS"), v);

  Versions machine = v;
  EXPECT_TRUE(version_differences(v, machine).empty());
  machine["cairo"] = "1.18.0";
  machine.erase("mesa");
  machine["pixman"] = "0.42.2";
  const auto d = version_differences(v, machine);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0], "cairo: baselines drawn with 1.16.0, this machine has 1.18.0");
  EXPECT_NE(d[1].find("mesa"), std::string::npos);
  EXPECT_NE(d[2].find("pixman"), std::string::npos);
}

TEST(Versions, BadFilesAreInputErrors) {
  dvp::test::TempDir dir;
  EXPECT_THROW((void)read_versions(dir.path() / "VERSIONS"), InputError);
  dvp::test::write_bytes(dir.path() / "VERSIONS", "cairo = 1.16\n");
  EXPECT_THROW((void)read_versions(dir.path() / "VERSIONS"), InputError);
  dvp::test::write_bytes(dir.path() / "VERSIONS", "cairo = \n");
  EXPECT_THROW((void)read_versions(dir.path() / "VERSIONS"), InputError);
}

}  // namespace
}  // namespace dvp::golden
