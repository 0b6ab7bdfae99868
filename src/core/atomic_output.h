// Output files written atomically: data goes to a hidden temporary file beside the
// destination (registered for removal on SIGINT/SIGTERM), renamed over it only when
// complete. Destinations are checked before any work: a symbolic link is written through
// (its target is replaced, the link stays), and an existing destination that is not a
// regular file (a FIFO, a device, a directory) is refused.
#pragma once

#include <string>

namespace pf {

// The file a write to `path` replaces: `path` itself, or the final target of the symbolic
// links it names (relative targets resolved against the link's folder). InputError for a
// loop of links.
std::string resolveOutputPath(const std::string& path);

// InputError (exit 2) when `path`, through its links, names an existing file that is not a
// regular file: the rename would replace a FIFO, device or socket with a plain file, and
// cannot replace a directory. Call it before the work whose result goes there.
void checkOutputPath(const std::string& path);

// Creates the missing folders of `path` (as a render farm's outputs need them). InputError
// (exit 2) naming the folder when one cannot be made (`/proc/nope/x.exr`, a file in the
// way): the output cannot be written as asked. Call it before the work, after
// checkOutputPath.
void createOutputFolder(const std::string& path);

// Removes the hidden temporary files `.NAME.tmp-HOST-PID-RANDOM` of `target` that a process
// of this machine left when it died without cleaning up (SIGKILL, a crash, a power cut):
// those whose HOST is this one and whose PID no longer exists. Files of other machines (on
// shared storage) and of live processes stay. AtomicOutput calls it for its target.
void removeStaleTempFiles(const std::string& target);

// The same for every file of the folder `dir`, in one listing: for a writer of many files
// into one folder (diff --html writes three thumbnails per layer), which then opens each
// with StaleTemporaries::AlreadyRemoved. A listing per file was quadratic: 30 000
// thumbnails took 8 minutes.
void removeStaleTempFilesIn(const std::string& dir);

enum class StaleTemporaries { Remove, AlreadyRemoved };

class AtomicOutput {
 public:
  // Resolves and checks `destination` (checkOutputPath), removes stale temporary files of
  // it (removeStaleTempFiles), then chooses the temporary name `.NAME.tmp-HOST-PID-RANDOM`
  // + `suffix` beside the resolved file and registers it for removal on SIGINT/SIGTERM.
  // Nothing is created yet: the writer creates tempPath().
  explicit AtomicOutput(const std::string& destination, const std::string& suffix = "",
                        StaleTemporaries stale = StaleTemporaries::Remove);
  ~AtomicOutput();  // removes the temporary file unless committed
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  const std::string& tempPath() const { return temp_; }
  const std::string& target() const { return target_; }  // the resolved destination

  // Renames the temporary file over the target. On failure the temporary file is removed
  // and RuntimeError names the destination as given.
  void commit();
  // Removes the temporary file (also done by the destructor).
  void discard();

 private:
  std::string destination_;
  std::string target_;
  std::string temp_;
  int slot_ = -1;
  bool done_ = false;
};

}  // namespace pf
