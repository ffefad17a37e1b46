#pragma once
// How much memory a process may use, so that a request the machine cannot hold (a huge film,
// a mesh file bigger than memory, an EXR header asking for a vast image) is refused with one
// clear line before anything is allocated, instead of ending in std::bad_alloc or the kernel's
// out-of-memory killer.

#include <cstdint>
#include <string>

namespace wf {

/// The memory this process may use, in bytes: the machine's physical memory, or the cgroup's
/// memory limit when that is lower (containers, Slurm jobs), or the limit SetMemoryLimit gave.
uint64_t MemoryLimitBytes();

/// Replaces the machine's figure (0 restores it). Tests and fuzz harnesses set a small limit so
/// that the refusals are exercised without huge inputs; tools never call it.
void SetMemoryLimit(uint64_t bytes);

/// "596 GB", "23.4 GB", "1.5 MB", "900 bytes": powers of 1024, three significant digits (whole
/// units from 100).
std::string FormatBytes(uint64_t bytes);

/// Throws wf::Error "<what> needs 596 GB; this machine has 24 GB" when `bytes` exceeds
/// MemoryLimitBytes(). `what` names the request ("the image", "mesh 'bunny.obj'").
void CheckFitsInMemory(const std::string& what, uint64_t bytes);

}  // namespace wf
