// An image file written the one way every image output is (walk-render's PNG and EXR,
// walk-preview's snapshot): encoded by OpenImageIO into memory, its bytes written through an
// AtomicFile with every write checked, then read back, pixels and all, before it may replace
// anything. OIIO's own PNG writer reports no failed write (a full disk gave a short file and
// success), so neither its writes nor its word are trusted.
#pragma once

#include <OpenImageIO/imageio.h>

#include <memory>
#include <string>
#include <string_view>

#include "solver/io/atomic_file.h"

namespace walk {

// Appends `bytes` to `file`; a full disk is said as such, in one line: "no space left
// writing TARGET (N bytes)". Other failures are AtomicFile's InputError.
void write_or_say_disk_full(AtomicFile& file, std::string_view bytes);

// Writes `pixels` (of `type`, laid out as `spec` says, channels interleaved) as an image in
// OIIO's `format` ("png", "exr") into an AtomicFile for `path`, and checks the file reads back
// as the same pixels. Returns the file written but not yet committed: the caller puts it in
// place, alone or with the other outputs of its run. Throws InputError naming the path.
std::unique_ptr<AtomicFile> write_checked_image(const std::string& path, const char* format,
                                                const OIIO::ImageSpec& spec, OIIO::TypeDesc type,
                                                const void* pixels);

}  // namespace walk
