#pragma once
// Atomic file writes, shared by the exporters (glTF, FBX, mesh sequences): the bytes go to a fresh temporary
// file beside the target (same folder, so the rename cannot cross file systems), are flushed to disk, and the
// temporary is renamed onto the target only once it is complete. A failed or interrupted write therefore never
// leaves a half-written target, and an existing file there stays intact until it is replaced whole.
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

}  // namespace zoo
