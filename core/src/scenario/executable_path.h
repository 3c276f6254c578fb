#pragma once
// Where the running program lives, so that an installed copy finds the data installed beside
// it wherever its prefix was moved; internal to the core library.

#include <filesystem>

namespace redlab::detail {

/// The running executable's path with symbolic links resolved (Linux's /proc/self/exe);
/// empty where the system does not say.
std::filesystem::path executablePath();

/// Whether `path` is `directory` or lies below it, both compared with symbolic links resolved.
/// False when either is empty.
bool isWithin(const std::filesystem::path& path, const std::filesystem::path& directory);

}  // namespace redlab::detail
