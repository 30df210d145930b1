#pragma once
// Publishing a file so that readers see either the old file or the complete new one, never a
// part, whatever fails (a full disk, EIO, a signal, a power cut), as SQLite and Git promise:
//   1. write a temporary in the target's own directory (same file system, so rename is atomic),
//   2. check every write and the close (a full disk often shows only at close or fsync),
//   3. fsync the data, 4. rename over the target, 5. fsync the directory (makes the rename
//   durable).
// On any error the temporary is removed and the target is untouched; the exception names the
// file and the reason (strerror). Every wvbi writer (HDF5 outputs, CSV, lock file, manifests,
// store index) goes through this.
//
// Temporaries are named `.<target name>.wvbi-tmp.<host>.<pid>.<n>` so that `wvbi gc` can tell
// wvbi's leftovers (of a killed process) from other people's files (is_wvbi_temporary()).

#include <filesystem>
#include <string>
#include <string_view>

namespace wvbi {

class AtomicFile {
 public:
  // Creates the temporary (O_EXCL, mode 0644 less the umask). Throws naming `target` if it
  // cannot.
  // `durable` = false skips the two fsyncs (still atomic, not durable across a power cut): for
  // logs and caches, whose loss costs nothing but time.
  explicit AtomicFile(std::filesystem::path target, bool durable = true);
  ~AtomicFile();  // removes the temporary unless commit() succeeded
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  const std::filesystem::path& target() const { return target_; }
  // For libraries that write by name (HDF5): write `temp_path()`, close it, then commit().
  const std::filesystem::path& temp_path() const { return temp_; }
  // Gives up the descriptor: the content comes from whoever writes temp_path() by name (they may
  // also replace it by a rename); commit() reopens it to sync it.
  void write_by_name() { close_fd(); }

  // Appends; every short write is retried, every error thrown (naming the target).
  void write(std::string_view data);
  // Flushes the data to disk, renames the temporary over the target and syncs the directory.
  void commit();

 private:
  void close_fd();
  std::filesystem::path target_;
  std::filesystem::path temp_;
  int fd_ = -1;
  bool committed_ = false;
  bool durable_ = true;
};

// The common case: the whole content at once.
void write_file_atomically(const std::filesystem::path& target, std::string_view data,
                           bool durable = true);

// fsync of a file written by someone else (a stage's output) before it is published.
void fsync_file(const std::filesystem::path& file);

// fsync of a directory (after a rename into it); throws naming the directory.
void fsync_directory(const std::filesystem::path& dir);

// A name made by AtomicFile (the pid is returned through `pid`, the host through `host`).
bool is_wvbi_temporary(const std::string& filename, std::string* host = nullptr,
                       long* pid = nullptr);

// "<what> '<file>': <strerror(err)>", the one format of I/O errors.
std::string io_error(std::string_view what, const std::filesystem::path& file, int err);

}  // namespace wvbi
