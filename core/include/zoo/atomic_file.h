#pragma once
// Atomic file writes, shared by the exporters (glTF, FBX, mesh sequences): the bytes go to a fresh temporary
// file beside the target (same folder, so the rename cannot cross file systems), are flushed to disk, and the
// temporary is renamed onto the target only once it is complete. A failed or interrupted write therefore never
// leaves a half-written target, and an existing file there stays intact until it is replaced whole.
//
// Temporaries are named ".NAME.tmp-PID-..." beside NAME. One left behind by a process that was killed while
// saving is removed by the next save of the same file (only those whose process no longer runs).
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace zoo {

/// Writes `bytes` to `path` atomically (see above). A file being replaced keeps its permission bits.
/// @param[in] path   target file; its folder must exist
/// @param[in] bytes  the whole content
/// Throws IoError naming `path` (folder missing, target is a folder, disk full, permissions, rename failed);
/// the temporary is removed in every case.
void write_file_atomically(const std::string& path, std::string_view bytes);

/// write_file_atomically for files that must survive a crash (projects and their weights): after the rename
/// the folder is synced too (best effort), so the new name is on disk. `before_rename` runs once the
/// temporary is complete and synced, just before the rename (tests simulate a crash there); if it throws,
/// the temporary is removed, the target is untouched and the exception propagates.
void write_file_durably(const std::string& path, std::string_view bytes,
                        const std::function<void()>& before_rename = {});

/// One file of a group written by write_files_atomically.
struct AtomicFile {
  std::string path;        ///< target file
  std::string_view bytes;  ///< its whole content (must outlive the call)
};

/// Writes files that belong together (a .gltf and its .bin) so that none is touched unless all can be written:
/// every file first goes to its own temporary beside its target; only when all temporaries are complete are
/// they renamed, in the order given (list the file that refers to the others last, so that a reader never
/// finds it before them). If creating or writing any temporary fails, every temporary is removed and no target
/// changes. Only a rename failing after an earlier one succeeded (practically: a target replaced by a folder
/// meanwhile) can leave the group half replaced; that is reported as IoError too.
/// @param[in] files  #files targets with their content; paths must be distinct
/// Throws IoError naming the file at fault.
void write_files_atomically(const std::vector<AtomicFile>& files);

/// A main file that refers to one sidecar file by name (a .gltf and its .bin, a project and its weights), written
/// so that a reader never pairs a new half with an old half, whenever the writer is killed: the sidecar goes under
/// a name made from its content (content_name), which main_bytes already refer to, so it never replaces a file
/// that the old main file uses (a sidecar already there with the same bytes is left as it is); then the main file
/// is replaced in one rename; only then are the main file's older sidecars (`stale_prefix`*`stale_suffix` in the
/// sidecar's folder, other than the new one, plus the names in `also_stale`: an older naming scheme) removed, with
/// the temporaries that killed saves of any of them left. A kill before the main rename leaves the old pair intact
/// (plus an unreferenced sidecar, removed by the next save); after it, the new pair. If the sidecar cannot be
/// written nothing changes; if the main file cannot be, the new sidecar is removed again and nothing changes
/// either. An empty `sidecar_path`: the main file has no sidecar now; it is written, then its old ones removed
/// (in the main file's folder).
/// @param[in] main_path, main_bytes        the main file and its whole content
/// @param[in] sidecar_path, sidecar_bytes  the sidecar (its name from content_name) and its content, or ""
/// @param[in] stale_prefix, stale_suffix   file names of this main file's sidecars, e.g. "walk." and ".bin"
/// @param[in] also_stale                   further file names (no folder) of its older sidecars, if any
/// Throws IoError naming the file at fault.
void write_file_with_sidecar(const std::string& main_path, std::string_view main_bytes, const std::string& sidecar_path,
                             std::string_view sidecar_bytes, const std::string& stale_prefix,
                             const std::string& stale_suffix, const std::vector<std::string>& also_stale = {});

/// The files in `dir` named `prefix` + 16 lowercase hex digits + `suffix` (content_name's names), sorted.
std::vector<std::string> content_named_files(const std::string& dir, const std::string& prefix,
                                             const std::string& suffix);

/// PREFIX + 16 hex digits of a 64-bit hash of `bytes` + SUFFIX, e.g. "walk.3f2a...c1.bin": the name under which
/// write_file_with_sidecar writes a sidecar.
std::string content_name(const std::string& prefix, std::string_view bytes, const std::string& suffix);

/// 64-bit FNV-1a hash of `bytes`.
std::uint64_t fnv1a64(std::string_view bytes);

/// Fault injection for tests: a hook called just before every step of the functions above that changes the
/// file system, with the step and the file it concerns (CreateTemporary, Write and Rename: the target; Remove:
/// the file removed). A test exits (simulating a kill) or throws from it at the n-th step to check what a crash
/// there leaves; a throw at CreateTemporary, Write (as a full disk would) or Rename is a failed step, the
/// temporary is removed. Empty by default; not for production use.
enum class FileStep { CreateTemporary, Write, Rename, Remove };
void set_file_step_hook(std::function<void(FileStep step, const std::string& path)> hook);

}  // namespace zoo
