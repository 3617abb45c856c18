#include "app/studio/annotation/checksums.h"

#include <gtest/gtest.h>

#include <string>

namespace app {
namespace {

TEST(Checksums, Crc32CheckValue) {
  EXPECT_EQ(crc32("123456789"), 0xCBF43926u);  // the catalogue's check value of CRC-32/ISO-HDLC
  EXPECT_EQ(crc32(""), 0u);
  EXPECT_EQ(crc32_hex("123456789"), "cbf43926");
}

TEST(Checksums, Sha256Fips180Vectors) {
  EXPECT_EQ(sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  // 56 bytes: the length no longer fits the first padding block.
  EXPECT_EQ(sha256_hex("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
  EXPECT_EQ(sha256_hex(std::string(1000000, 'a')),
            "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Checksums, Sha256SeesEveryByte) {
  std::string a(200, 'x'), b = a;
  b[137] = 'y';
  EXPECT_NE(sha256_hex(a), sha256_hex(b));
}

}  // namespace
}  // namespace app
