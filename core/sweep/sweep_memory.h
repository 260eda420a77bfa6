#pragma once
/// @file
/// A sweep holds every sample's result until its outputs are written (the statistics need
/// them all). Before it allocates them, the bytes are estimated and compared with what the
/// process may use — the physical memory, or the address-space limit (RLIMIT_AS) when
/// lower — so that a sweep too large for the machine is refused up front naming its sample
/// count and the memory it would need, not ended part-way by std::bad_alloc.

#include <cstdint>
#include <string_view>

namespace drogue::core::sweep {

/// The bytes the process may use: min(physical memory, RLIMIT_AS); 0 when unknown.
std::uint64_t UsableMemoryBytes();

/// Throws InputError "sweep.samples = N: … about X GB (B bytes a sample) …, more than the
/// Y GB this process may use (…); `hint`" when samples × bytes_per_sample exceed
/// UsableMemoryBytes().
void CheckSweepMemory(std::int64_t samples, std::uint64_t bytes_per_sample, std::string_view hint);

}  // namespace drogue::core::sweep
