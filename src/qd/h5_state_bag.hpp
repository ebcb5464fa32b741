#pragma once
// StateBags in HDF5 (the map file's /emitters group, docs/archive-format.md): scalars as
// attributes (text fixed-length, as everywhere in the file), vectors as 1-D datasets; and their
// part of the file's content digest. Internal to archive_file.cpp.

#include <H5Cpp.h>

#include <cstdint>
#include <functional>
#include <string>

#include "safeite/qd/state_bag.hpp"

namespace safeite::qd::h5 {

void write_state_bag(H5::Group& group, const StateBag& bag);
// Every attribute and dataset of `group`, in name order; `fail` (which must throw) gets what is
// wrong, naming the object by `where` ("/emitters/emitter_0/").
StateBag read_state_bag(const H5::Group& group, const std::string& where,
                        const std::function<void(const std::string&)>& fail);
// FNV-1a over the fields in name order (the order read_state_bag returns them in).
std::uint64_t hash_state_bag(const StateBag& bag, std::uint64_t h);

}  // namespace safeite::qd::h5
