#include "scenario/executable_path.h"

#include <algorithm>
#include <iterator>
#include <system_error>

namespace redlab::detail {

namespace fs = std::filesystem;

fs::path executablePath() {
  std::error_code error;
  fs::path path = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : path;
}

bool isWithin(const fs::path& path, const fs::path& directory) {
  if (path.empty() || directory.empty())
    return false;
  std::error_code error;
  const fs::path inner = fs::weakly_canonical(path, error);
  if (error)
    return false;
  const fs::path outer = fs::weakly_canonical(directory, error);
  if (error)
    return false;
  // Component by component, so that /work/build-old is not taken to be inside /work/build. A
  // trailing separator leaves an empty last component, which matches nothing and is skipped.
  auto first = outer.begin();
  auto last = outer.end();
  if (first != last && std::prev(last)->empty())
    --last;
  return std::distance(first, last) <= std::distance(inner.begin(), inner.end()) &&
         std::equal(first, last, inner.begin());
}

}  // namespace redlab::detail
