#pragma once
// Existence checks on paths that come from users' files and command lines. std::filesystem's
// throwing overloads raise filesystem_error for a name the OS refuses (too long, a component that
// is a file, no permission); these answer "no" instead, so the caller's named InputError ("scenario
// file not found", with file and field) is what the user sees.
#include <filesystem>

namespace ftsim::paths {

bool exists(const std::filesystem::path& p) noexcept;
bool is_file(const std::filesystem::path& p) noexcept;
bool is_folder(const std::filesystem::path& p) noexcept;

}  // namespace ftsim::paths
