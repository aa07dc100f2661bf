// The files the server serves, from a real folder: kept in memory with a gzip copy, fresh after
// a rebuild, never from outside the folder.
#include "server/static_files.hpp"

#include <unistd.h>
#include <zlib.h>

#include <fstream>
#include <thread>

#include <gtest/gtest.h>

namespace aspectlab::server {
namespace {

namespace fs = std::filesystem;

std::string gunzip(const std::string& in) {
  z_stream z{};
  EXPECT_EQ(inflateInit2(&z, 15 + 16), Z_OK);
  std::string out(1 << 20, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = uInt(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  EXPECT_EQ(inflate(&z, Z_FINISH), Z_STREAM_END);
  out.resize(z.total_out);
  inflateEnd(&z);
  return out;
}

class StaticFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("aspectlab-static-" + std::to_string(getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "root" / "assets");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }
  fs::path dir_;
};

TEST_F(StaticFilesTest, AFileIsServedWithItsTypeAndAGzipCopyThatInflatesToIt) {
  std::string js;
  for (int i = 0; i < 400; ++i) js += "console.log('line " + std::to_string(i) + "');\n";
  write(dir_ / "root" / "assets" / "app-1.js", js);
  const StaticFiles files(dir_ / "root");
  const auto f = files.find("assets/app-1.js");
  ASSERT_TRUE(f);
  EXPECT_EQ(*f->body, js);
  EXPECT_EQ(f->content_type, "text/javascript; charset=utf-8");
  ASSERT_TRUE(f->gzip);
  EXPECT_LT(f->gzip->size(), js.size() / 4);
  EXPECT_EQ(gunzip(*f->gzip), js);
  EXPECT_EQ(files.find("assets/app-1.js")->body.get(), f->body.get());  // from memory the second time
}

TEST_F(StaticFilesTest, ARewrittenFileIsServedFresh) {
  write(dir_ / "root" / "index.html", "<p>one</p>");
  const StaticFiles files(dir_ / "root");
  const std::string etag = files.find("index.html")->etag;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // a later modification time
  write(dir_ / "root" / "index.html", "<p>two, longer</p>");
  const auto f = files.find("index.html");
  EXPECT_EQ(*f->body, "<p>two, longer</p>");
  EXPECT_NE(f->etag, etag);
  fs::remove(dir_ / "root" / "index.html");
  EXPECT_FALSE(files.find("index.html"));
}

TEST_F(StaticFilesTest, NothingOutsideTheRootNorAnOddNameIsServed) {
  write(dir_ / "secret.txt", "secret");
  write(dir_ / "root" / "a.txt", "inside");
  const StaticFiles files(dir_ / "root");
  ASSERT_TRUE(files.find("a.txt"));
  fs::create_symlink(dir_ / "secret.txt", dir_ / "root" / "leak.txt");
  EXPECT_FALSE(files.find("leak.txt"));
  // A cached file swapped for a link that leads out is not served either.
  fs::remove(dir_ / "root" / "a.txt");
  fs::create_symlink(dir_ / "secret.txt", dir_ / "root" / "a.txt");
  EXPECT_FALSE(files.find("a.txt"));
  for (const std::string rel : {"../secret.txt", ".hidden", "assets/", "", "assets//x", "assets"})
    EXPECT_FALSE(files.find(rel)) << rel;
  EXPECT_THROW(files.find(std::string("a.txt\0.js", 9)), std::invalid_argument);
  EXPECT_THROW(files.find("a\\b"), std::invalid_argument);
}

}  // namespace
}  // namespace aspectlab::server
