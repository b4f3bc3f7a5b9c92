#pragma once

// A particle set in a session file (run/SessionFile.h): every map tile and path node the
// particles share is stored once and shared again when read, so the file is about the size of
// the filter's memory (report.json "memory") and a restored set copies as cheaply as the saved
// one. Values round-trip bit for bit.

#include <rbpf/filter/Particle.h>

#include <vector>

namespace rbpf {
class BinaryReader;
class BinaryWriter;
}  // namespace rbpf

namespace rbpf::filter {

void writeParticles(BinaryWriter& out, const std::vector<Particle>& particles);
/// What writeParticles wrote. IoError (BinaryReader::fail) for data that cannot be a particle
/// set: a tile or node index out of range, an enum value of no kind, a grid index that does
/// not match its tiles.
std::vector<Particle> readParticles(BinaryReader& in);

}  // namespace rbpf::filter
