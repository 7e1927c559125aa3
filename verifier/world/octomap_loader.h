#pragma once
// Loads an OctoMap binary tree (.bt) for the arm's 3-D collision checks.
//
// The file is validated completely before OctoMap sees it: OctoMap's reader trusts its input
// (it recurses without a depth bound and reads past the end of a truncated file), so a corrupt
// .bt must never reach it. OctoMap headers stay out of this header; fcl::OcTree takes the
// shared_ptr as it is.

#include <cstdint>
#include <filesystem>
#include <memory>

namespace octomap {
class OcTree;
}

namespace rcl::verifier {

/// Largest .bt accepted (an OcTree node costs 2 bits to 2 bytes on disk, ~40 bytes in memory).
inline constexpr std::uintmax_t kMaxOctomapBytes = 256u << 20;

/// Throws LoadError naming the file and the problem.
std::shared_ptr<const octomap::OcTree> loadOctomap(const std::filesystem::path& path);

} // namespace rcl::verifier
