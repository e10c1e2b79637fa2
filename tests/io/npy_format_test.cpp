#include "io/npy_format.h"

#include <gtest/gtest.h>

#include "core/errors.h"

namespace supple {
namespace {

TEST(NpyFormat, RoundTripAndHeaderLayout) {
  ImageStack im(3, 5, 7);
  for (std::size_t k = 0; k < im.data.size(); ++k) im.data[k] = float(k) * 0.25f;
  const std::string bytes = encode_npy(im);
  EXPECT_EQ(bytes.compare(0, 6, "\x93NUMPY"), 0);
  const std::size_t hlen = std::size_t(std::uint8_t(bytes[8])) | (std::size_t(std::uint8_t(bytes[9])) << 8);
  EXPECT_EQ((10 + hlen) % 64, 0u);
  EXPECT_NE(bytes.find("'shape': (3, 5, 7)"), std::string::npos);
  const ImageStack back = decode_npy(bytes, "x.npy");
  EXPECT_EQ(back.channels, 3);
  EXPECT_EQ(back.rows, 5);
  EXPECT_EQ(back.cols, 7);
  EXPECT_EQ(back.data, im.data);
}

TEST(NpyFormat, BrokenDataIsRejected) {
  ImageStack im(3, 4, 4);
  const std::string good = encode_npy(im);
  EXPECT_THROW(decode_npy("", "a.npy"), InputError);
  EXPECT_THROW(decode_npy("not numpy at all", "a.npy"), InputError);
  EXPECT_THROW(decode_npy(good.substr(0, good.size() - 4), "a.npy"), InputError);
  std::string wrong = good;
  wrong.replace(wrong.find("<f4"), 3, "<f8");
  EXPECT_THROW(decode_npy(wrong, "a.npy"), InputError);
  try {
    decode_npy("junk", "named.npy");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "named.npy");
  }
}

}  // namespace
}  // namespace supple
