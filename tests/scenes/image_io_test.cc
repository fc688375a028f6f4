// 16-bit PNG depth/label images: a round trip keeps every pixel, and bad files are refused
// with the file named, including a forged header that announces more rows than the file can
// hold (refused before the rows are allocated).
#include "scenes/image_io.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenes/scene_io.h"
#include "tests/expect_throws.h"

namespace supportbench {
namespace {

Image16 Ramp(int width, int height) {
  Image16 image{width, height, {}};
  for (int i = 0; i < width * height; ++i) image.pixels.push_back(static_cast<std::uint16_t>(i));
  return image;
}

// CRC-32 of PNG chunks (ISO 3309), to forge a header that passes libpng's CRC check.
std::uint32_t Crc32(const std::string& bytes) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (unsigned char c : bytes) {
    crc ^= c;
    for (int k = 0; k < 8; ++k) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void PutBigEndian(std::uint32_t v, std::string* bytes, std::size_t at) {
  for (int k = 0; k < 4; ++k) (*bytes)[at + k] = static_cast<char>((v >> (24 - 8 * k)) & 0xFF);
}

// `png` with its IHDR width and height replaced (and the chunk's CRC recomputed).
std::string WithDimensions(std::string png, std::uint32_t width, std::uint32_t height) {
  // Signature (8), IHDR length (4), "IHDR" (4), width at 16, height at 20, ..., CRC at 29.
  PutBigEndian(width, &png, 16);
  PutBigEndian(height, &png, 20);
  PutBigEndian(Crc32(png.substr(12, 17)), &png, 29);
  return png;
}

TEST(ImageIoTest, RoundTripKeepsEveryPixel) {
  const Image16 image = Ramp(8, 6);
  const Image16 back = DecodePng16Image(EncodePng16(image), "ramp.png", "depth");
  EXPECT_EQ(back.width, 8);
  EXPECT_EQ(back.height, 6);
  EXPECT_EQ(back.pixels, image.pixels);
}

// The forged header is a valid PNG header (libpng reads it), so only the size check refuses
// it; the same bytes with the true dimensions still decode.
TEST(ImageIoTest, HeaderAnnouncingMoreThanTheFileHoldsIsRefused) {
  const std::string png = EncodePng16(Ramp(8, 6));
  EXPECT_EQ(DecodePng16Image(WithDimensions(png, 8, 6), "same.png", "depth").pixels.size(), 48u);
  try {
    DecodePng16Image(WithDimensions(png, kMaxImageSide, kMaxImageSide), "forged.png", "depth");
    FAIL() << "a 16384 x 16384 header in " << png.size() << " bytes was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("forged.png"), std::string::npos) << what;
    EXPECT_NE(what.find("cannot hold the 16384 x 16384"), std::string::npos) << what;
  }
}

TEST(ImageIoTest, NotAPngNamesTheFile) {
  try {
    DecodePng16Image("hello", "x.png", "label");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.png: not a PNG file (label image expected)"),
              std::string::npos)
        << e.what();
  }
}

// A depth PNG that is a symlink to /dev/zero, or a FIFO with no writer, is refused at once
// naming the file and its kind, checked before any open (a blocking open or an endless read
// would hang here, which ctest's --timeout reports); a PNG file much larger than its header
// explains is refused unread.
TEST(ImageIoTest, SpecialAndOversizedFilesAreRefused) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("supportbench_image_io_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string zero = (dir / "zero.png").string();
  fs::create_symlink("/dev/zero", zero);
  const std::string fifo = (dir / "fifo.png").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THROWS_WITH(ReadDepthPng(zero), InputError, zero, "a character device");
  EXPECT_THROWS_WITH(ReadLabelPng(fifo), InputError, fifo, "a FIFO");
  EXPECT_THROWS_WITH(ReadCameraJson(fifo), InputError, fifo, "a FIFO");
  EXPECT_THROWS_WITH(ReadCloudPcd(zero), InputError, zero, "a character device");

  // 8 x 6 pixels explain about 100 bytes; 2 MiB of trailing bytes are refused unread.
  const std::string png = EncodePng16(Ramp(8, 6));
  const std::string padded = (dir / "padded.png").string();
  std::ofstream(padded, std::ios::binary) << png;
  EXPECT_EQ(ReadDepthPng(padded).pixels, Ramp(8, 6).pixels);
  fs::resize_file(padded, 2u << 20);
  EXPECT_THROWS_WITH(ReadDepthPng(padded), InputError, padded, "bytes this input may have");

  // A PCD is read as far as its POINTS line declares: one byte more is refused unread.
  const std::vector<LabeledPoint> points(3);
  const std::string pcd = EncodePcd(points);
  const std::string cloud = (dir / "cloud.pcd").string();
  std::ofstream(cloud, std::ios::binary) << pcd;
  EXPECT_EQ(ReadCloudPcd(cloud).size(), 3u);
  fs::resize_file(cloud, pcd.size() + 1);
  EXPECT_THROWS_WITH(ReadCloudPcd(cloud), InputError, cloud,
                     "more than the " + std::to_string(pcd.size()) + " bytes");
  std::ofstream(cloud, std::ios::binary) << std::string(8192, '#');
  EXPECT_THROWS_WITH(ReadCloudPcd(cloud), InputError, cloud, "PCD header has no DATA line");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace supportbench
