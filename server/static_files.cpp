#include "server/static_files.hpp"

#include <sys/stat.h>
#include <zlib.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace aspectlab::server {

namespace fs = std::filesystem;

namespace {

constexpr std::size_t kMaxCachedFile = 8 * 1024 * 1024;
constexpr std::size_t kMaxCachedTotal = 64 * 1024 * 1024;

const std::map<std::string, std::string, std::less<>>& mime_types() {
  static const std::map<std::string, std::string, std::less<>> m = {{".html", "text/html; charset=utf-8"},
                                                                    {".js", "text/javascript; charset=utf-8"},
                                                                    {".css", "text/css; charset=utf-8"},
                                                                    {".json", "application/json"},
                                                                    {".md", "text/markdown; charset=utf-8"},
                                                                    {".svg", "image/svg+xml"},
                                                                    {".png", "image/png"},
                                                                    {".ico", "image/x-icon"},
                                                                    {".map", "application/json"},
                                                                    {".txt", "text/plain; charset=utf-8"},
                                                                    {".csv", "text/csv; charset=utf-8"},
                                                                    {".woff2", "font/woff2"}};
  return m;
}

bool compressible(const std::string& content_type) {
  return content_type.rfind("text/", 0) == 0 || content_type == "application/json" || content_type == "image/svg+xml";
}

// gzip (RFC 1952) of `in`, or null when it would not save a tenth.
std::shared_ptr<const std::string> gzip(const std::string& in) {
  z_stream z{};
  if (deflateInit2(&z, 9, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK) return nullptr;
  std::string out(deflateBound(&z, uLong(in.size())) + 32, '\0');
  z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
  z.avail_in = uInt(in.size());
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = uInt(out.size());
  const int rc = deflate(&z, Z_FINISH);
  out.resize(z.total_out);
  deflateEnd(&z);
  if (rc != Z_STREAM_END || out.size() * 10 > in.size() * 9) return nullptr;
  return std::make_shared<const std::string>(std::move(out));
}

// Plain segments only: none empty, none hidden (which also keeps out "." and "..").
bool plain_segments(std::string_view rel) {
  if (rel.empty()) return false;
  for (std::size_t start = 0;;) {
    const std::size_t end = std::min(rel.find('/', start), rel.size());
    if (end == start || rel[start] == '.') return false;
    if (end == rel.size()) return true;
    start = end + 1;
  }
}

}  // namespace

std::optional<StaticFile> StaticFiles::find(const std::string& rel) const {
  for (const char ch : rel)  // a NUL would end the name the file system sees, not the one we check
    if (static_cast<unsigned char>(ch) < 0x20 || ch == '\\')
      throw std::invalid_argument("a file path may not hold control characters or backslashes");
  if (!plain_segments(rel)) return std::nullopt;
  struct stat st {};
  if (::stat((root_ / rel).c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  const std::int64_t mtime_ns = std::int64_t(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec;
  {
    std::shared_lock lock(mutex_);
    auto it = cache_.find(rel);
    if (it != cache_.end() && it->second.size == std::uint64_t(st.st_size) && it->second.inode == st.st_ino &&
        it->second.mtime_ns == mtime_ns)
      return it->second.file;
  }
  std::optional<Entry> e = load(rel);
  if (!e) return std::nullopt;
  std::unique_lock lock(mutex_);
  auto it = cache_.find(rel);
  if (it != cache_.end()) {
    cached_bytes_ -= it->second.size;
    cache_.erase(it);
  }
  if (e->size <= kMaxCachedFile && cached_bytes_ + e->size <= kMaxCachedTotal) {
    cached_bytes_ += e->size;
    cache_.emplace(rel, *e);
  }
  return e->file;
}

std::optional<StaticFiles::Entry> StaticFiles::load(const std::string& rel) const {
  // Only real paths inside the root: a symbolic link that leads out of it is not served.
  std::error_code ec;
  const fs::path real = fs::canonical(root_ / rel, ec);
  const fs::path real_root = ec ? fs::path{} : fs::canonical(root_, ec);
  if (ec || std::mismatch(real_root.begin(), real_root.end(), real.begin(), real.end()).first != real_root.end())
    return std::nullopt;
  std::ifstream in(real, std::ios::binary);
  struct stat st {};
  if (!in || ::stat(real.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  std::ostringstream body;
  body << in.rdbuf();
  Entry e;
  e.size = std::uint64_t(st.st_size);
  e.inode = st.st_ino;
  e.mtime_ns = std::int64_t(st.st_mtim.tv_sec) * 1'000'000'000 + st.st_mtim.tv_nsec;
  auto mt = mime_types().find(fs::path(rel).extension().string());
  e.file.content_type = mt == mime_types().end() ? "application/octet-stream" : mt->second;
  e.file.body = std::make_shared<const std::string>(body.str());
  if (compressible(e.file.content_type) && e.file.body->size() >= 256) e.file.gzip = gzip(*e.file.body);
  char tag[64];
  std::snprintf(tag, sizeof tag, "\"%llx-%llx\"", static_cast<unsigned long long>(e.size),
                static_cast<unsigned long long>(e.mtime_ns));
  e.file.etag = tag;
  return e;
}

}  // namespace aspectlab::server
