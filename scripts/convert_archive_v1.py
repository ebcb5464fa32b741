#!/usr/bin/python3
"""Convert a safe-ite map (or checkpoint) of archive format version 1 to version 2.

Version 1 stored text as variable-length HDF5 strings; version 2 stores the same text as
fixed-length, NUL-padded strings (docs/archive-format.md explains why). Nothing else changed, so
the conversion copies every group, dataset and attribute, rewrites the strings and sets
format_version to 2. The content checksum covers the content, not the layout: it stays valid, and
safe-ite's loader verifies it on the converted file.

    /usr/bin/python3 scripts/convert_archive_v1.py OLD.h5 NEW.h5
    /usr/bin/python3 scripts/convert_archive_v1.py --in-place map.h5     # keeps map.h5.v1

The output is written to a temporary file and renamed into place, so an interrupted conversion
never leaves a half-written map. Needs Debian's python3-h5py and python3-numpy.
"""
import argparse
import os
import shutil
import sys

import h5py
import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import map_file  # noqa: E402  (same folder: the map reader's format and version check)


def fixed_strings(values):
    """Encodes str/bytes values as one fixed-length UTF-8 array (width >= 1, like the C++ writer)."""
    encoded = [v.encode("utf-8") if isinstance(v, str) else bytes(v) for v in values]
    width = max([1] + [len(b) for b in encoded])
    return np.array(encoded, dtype=h5py.string_dtype("utf-8", width))


def is_text(dtype):
    return h5py.check_string_dtype(dtype) is not None


def convert_value(value, dtype):
    if not is_text(dtype):
        return value, None
    if np.ndim(value) == 0:
        arr = fixed_strings([value])
        return arr[0], arr.dtype
    arr = fixed_strings(list(np.asarray(value, dtype=object).ravel()))
    return arr.reshape(np.shape(value)), arr.dtype


def copy_attrs(src, dst):
    for name in src.attrs:
        dtype = src.attrs.get_id(name).dtype
        value, fixed = convert_value(src.attrs[name], dtype)
        if name == "format_version":
            value = np.int32(2)
        if fixed is not None:
            dst.attrs.create(name, value, dtype=fixed)
        else:
            dst.attrs.create(name, value, dtype=dtype)


def copy_group(src, dst):
    copy_attrs(src, dst)
    for name, obj in src.items():
        if isinstance(obj, h5py.Group):
            copy_group(obj, dst.create_group(name))
        elif is_text(obj.dtype):
            value, fixed = convert_value(obj.asstr()[()] if obj.shape != (0,) else np.array([], dtype=object),
                                         obj.dtype)
            ds = dst.create_dataset(name, data=value if obj.shape != (0,) else None, shape=obj.shape,
                                    dtype=fixed if fixed is not None else h5py.string_dtype("utf-8", 1))
            copy_attrs(obj, ds)
        else:
            ds = dst.create_dataset(name, data=obj[()], dtype=obj.dtype)
            copy_attrs(obj, ds)


def convert(src_path, dst_path):
    try:
        source = map_file.open_map(src_path, versions=(1,))
    except map_file.MapError as e:
        sys.exit(f"convert_archive_v1: {e}")
    with source:
        src = source.h5
        tmp = f"{dst_path}.tmp.{os.getpid()}"
        try:
            with h5py.File(tmp, "w", libver=("v108", "latest")) as dst:
                copy_group(src, dst)
            with open(tmp, "rb") as f:
                os.fsync(f.fileno())
            os.replace(tmp, dst_path)
        except BaseException:
            if os.path.exists(tmp):
                os.remove(tmp)
            raise


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("input", help="a version-1 map or checkpoint (.h5)")
    parser.add_argument("output", nargs="?", help="where to write the version-2 file")
    parser.add_argument("--in-place", action="store_true", help="replace INPUT, keeping the original as INPUT.v1")
    args = parser.parse_args()
    if args.in_place == (args.output is not None):
        parser.error("give either OUTPUT or --in-place")
    if args.in_place:
        shutil.copy2(args.input, args.input + ".v1")
        convert(args.input + ".v1", args.input)
        print(f"convert_archive_v1: {args.input} is now version 2 (original kept as {args.input}.v1)")
    else:
        if os.path.abspath(args.input) == os.path.abspath(args.output):
            parser.error("OUTPUT is INPUT: use --in-place")
        convert(args.input, args.output)
        print(f"convert_archive_v1: wrote {args.output} (version 2)")


if __name__ == "__main__":
    main()
