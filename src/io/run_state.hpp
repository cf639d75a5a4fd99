#pragma once
/// The complete dynamic state of a DEM run (simulation, protocol cursor, stage internals,
/// force-pass states) written to and read from an Archive: what a checkpoint holds beyond
/// the scenario. Loading expects a Simulation and Protocol built from the same scenario
/// (build_simulation / build_protocol); the state then continues bit for bit.
#include "core/archive.hpp"
#include "drivers/protocol.hpp"

namespace pendular::io {
using namespace pendular::core;
using namespace pendular::drivers;

/// Writes everything that affects later steps: particle arrays (with mass scaling), walls,
/// pair table (history, bridge slots, current-step outputs), wall candidates, neighbour-list
/// build state, contact parameters, time step, time, step, the cursor, every stage's state
/// and every extra pass's state.
void save_run_state(ArchiveWriter& a, const Simulation& sim, const Protocol& protocol,
                    const ProtocolCursor& cursor);

/// Reads what save_run_state wrote into a freshly built simulation and protocol. Throws
/// InputError when the data does not match them (another scenario, a damaged file).
void load_run_state(ArchiveReader& a, Simulation& sim, Protocol& protocol, ProtocolCursor& cursor);

/// FNV-1a 64 hash of the kinematic state (positions, velocities, spins, radii, walls, step):
/// two runs with equal hashes are in the same state bit for bit (summary.json's state_hash).
std::uint64_t state_hash(const Simulation& sim);

} // namespace pendular::io
