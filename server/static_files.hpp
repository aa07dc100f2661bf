// A folder served over HTTP (the built web app, the report): only regular files whose real
// path lies inside the folder, by plain segments (no "..", no hidden names, no control
// characters or backslashes). Files are kept in memory with a gzip copy, checked against the
// disk by one stat per request, so a rebuilt file is served fresh and a request costs no reads.
#pragma once
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <shared_mutex>
#include <string>

namespace aspectlab::server {

struct StaticFile {
  std::shared_ptr<const std::string> body;
  std::shared_ptr<const std::string> gzip;  // null when compressing does not pay
  std::string content_type;
  std::string etag;
};

class StaticFiles {
 public:
  explicit StaticFiles(std::filesystem::path root) : root_(std::move(root)) {}
  const std::filesystem::path& root() const { return root_; }

  // The file at `rel` (a path below the root, "a/b.js"); nullopt when there is none to serve.
  // Throws std::invalid_argument for a name no file may have (control characters, backslash).
  std::optional<StaticFile> find(const std::string& rel) const;

 private:
  struct Entry {
    StaticFile file;
    std::uint64_t size = 0, inode = 0;
    std::int64_t mtime_ns = 0;
  };
  std::optional<Entry> load(const std::string& rel) const;

  std::filesystem::path root_;
  mutable std::shared_mutex mutex_;
  mutable std::map<std::string, Entry, std::less<>> cache_;
  mutable std::size_t cached_bytes_ = 0;
};

}  // namespace aspectlab::server
