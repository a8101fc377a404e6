#!/usr/bin/python3
"""Check an XDMF index (such as polydem's DIR/snapshots.xmf) against the HDF5 files it names.

Usage: check_xdmf.py FILE.xmf

Checks that
  - the file is well-formed XML with an Xdmf root and a Domain;
  - every DataItem with Format="HDF" names an existing file (relative to the .xmf's folder) and
    dataset, whose shape equals the declared Dimensions and whose dtype matches the declared
    NumberType (Float, Int, UInt, Char, UChar; default Float) and Precision (bytes; default 4),
    stored little-endian;
  - every uniform grid's Topology agrees with its connectivity (NumberOfElements or Dimensions
    times the nodes per element) and every connectivity index is within the grid's point count
    (from its Geometry); Attributes have one row per node (Center="Node") or cell ("Cell");
  - the Time values of the grids of a temporal collection increase strictly, and a grid inside one
    of them carries the same time as its parent if it has a Time of its own.
Prints a summary and exits 0, or prints one line per failure naming the item and exits 1.
"""

import os
import sys
import xml.etree.ElementTree as ET

import h5py
import numpy as np

NODES_PER_CELL = {"triangle": 3, "quadrilateral": 4, "tetrahedron": 4, "pyramid": 5, "wedge": 6, "hexahedron": 8}
KINDS = {"float": "f", "int": "i", "uint": "u", "char": "i", "uchar": "u"}


class Checker:
    def __init__(self, xmf):
        self.xmf = xmf
        self.folder = os.path.dirname(os.path.abspath(xmf))
        self.failures = []
        self.datasets = 0
        self.grids = 0
        self.times = []

    def fail(self, item, msg):
        self.failures.append(f"{item}: {msg}")

    def dims_of(self, item, node):
        text = node.get("Dimensions")
        if text is None:
            self.fail(item, "no Dimensions")
            return None
        try:
            return tuple(int(d) for d in text.split())
        except ValueError:
            self.fail(item, f"Dimensions '{text}' are not integers")
            return None

    def data_item(self, item, node, want_values=False):
        """Checks one DataItem; returns (shape, values or None), or None when it failed."""
        fmt = node.get("Format", "XML")
        dims = self.dims_of(item, node)
        if dims is None:
            return None
        if fmt != "HDF":
            return dims, None  # inline data: only the declared shape is used
        ref = (node.text or "").strip()
        item = f"{item} DataItem '{ref}'"
        if ":" not in ref:
            self.fail(item, "not of the form FILE:/DATASET")
            return None
        fname, dname = ref.split(":", 1)
        path = os.path.join(self.folder, fname)
        if not os.path.isfile(path):
            self.fail(item, f"file '{path}' does not exist")
            return None
        try:
            with h5py.File(path, "r") as f:
                if dname not in f or not isinstance(f[dname], h5py.Dataset):
                    self.fail(item, f"no dataset '{dname}' in '{path}'")
                    return None
                d = f[dname]
                self.datasets += 1
                ok = self.check_type(item, node, d.dtype)
                if tuple(d.shape) != dims:
                    self.fail(item, f"declares Dimensions {dims}, the dataset has shape {tuple(d.shape)}")
                    ok = False
                values = d[()] if (want_values and ok) else None
        except OSError as e:
            self.fail(item, f"cannot read '{path}': {e}")
            return None
        return (dims, values) if ok else None

    def check_type(self, item, node, dtype):
        number = node.get("NumberType", node.get("DataType", "Float"))
        precision = node.get("Precision", "4")
        kind = KINDS.get(number.lower())
        if kind is None:
            self.fail(item, f"unknown NumberType '{number}'")
            return False
        if dtype.kind != kind or str(dtype.itemsize) != precision:
            self.fail(item, f"declares NumberType {number} Precision {precision}, the dataset is {dtype}")
            return False
        if dtype.byteorder == ">" or (dtype.byteorder == "=" and sys.byteorder != "little"):
            self.fail(item, f"the dataset is not little-endian ({dtype.str})")
            return False
        return True

    def geometry_points(self, item, grid):
        geo = grid.find("Geometry")
        if geo is None:
            self.fail(item, "no Geometry")
            return None
        gtype = geo.get("GeometryType", geo.get("Type", "XYZ")).upper()
        items = geo.findall("DataItem")
        res = [self.data_item(f"{item} Geometry", d) for d in items]
        if not items or any(r is None for r in res):
            if not items:
                self.fail(item, "Geometry has no DataItem")
            return None
        width = {"XYZ": 3, "XY": 2}.get(gtype)
        if width is not None:
            dims = res[0][0]
            n = int(np.prod(dims))
            if n % width:
                self.fail(f"{item} Geometry", f"{dims} does not hold {gtype} triples/pairs")
                return None
            return n // width
        return int(np.prod(res[0][0]))  # X_Y_Z, VXVYVZ: one array per axis

    def topology_cells(self, item, grid, points):
        topo = grid.find("Topology")
        if topo is None:
            self.fail(item, "no Topology")
            return None
        ttype = topo.get("TopologyType", topo.get("Type", "")).lower()
        per = NODES_PER_CELL.get(ttype, int(topo.get("NodesPerElement", "1")))
        declared = topo.get("NumberOfElements", topo.get("Dimensions"))
        if declared is None:
            self.fail(f"{item} Topology", "neither NumberOfElements nor Dimensions")
            return None
        cells = int(np.prod([int(d) for d in declared.split()]))
        conn = topo.find("DataItem")
        if conn is None:
            return cells  # implicit connectivity
        res = self.data_item(f"{item} Topology", conn, want_values=True)
        if res is None:
            return None
        dims, values = res
        if int(np.prod(dims)) != cells * per:
            self.fail(f"{item} Topology", f"{cells} {ttype} cells of {per} nodes, the connectivity has shape {dims}")
            return None
        if values is not None and points is not None and values.size:
            lo, hi = int(values.min()), int(values.max())
            if lo < 0 or hi >= points:
                self.fail(f"{item} Topology", f"connectivity indices {lo}..{hi} outside the {points} points")
        return cells

    def uniform(self, item, grid):
        self.grids += 1
        points = self.geometry_points(item, grid)
        cells = self.topology_cells(item, grid, points)
        for a in grid.findall("Attribute"):
            name = a.get("Name", "?")
            center = a.get("Center", "Node")
            rows = {"Node": points, "Cell": cells}.get(center)
            for d in a.findall("DataItem"):
                res = self.data_item(f"{item} Attribute '{name}'", d)
                if res is not None and rows is not None and res[0][0] != rows:
                    self.fail(f"{item} Attribute '{name}'", f"{res[0][0]} rows, the grid has {rows} {center} items")

    def time_of(self, item, grid):
        t = grid.find("Time")
        if t is None or t.get("Value") is None:
            return None
        try:
            return float(t.get("Value"))
        except ValueError:
            self.fail(item, f"Time Value '{t.get('Value')}' is not a number")
            return None

    def grid(self, parent, grid, parent_time=None):
        item = f"{parent}/{grid.get('Name', '?')}"
        time = self.time_of(item, grid)
        if time is not None and parent_time is not None and time != parent_time:
            self.fail(item, f"Time {time} differs from its collection's {parent_time}")
        if grid.get("GridType", "Uniform") == "Collection":
            temporal = grid.get("CollectionType", "Spatial") == "Temporal"
            last = None
            for child in grid.findall("Grid"):
                ct = self.time_of(f"{item}/{child.get('Name', '?')}", child)
                if temporal:
                    if ct is None:
                        self.fail(f"{item}/{child.get('Name', '?')}", "a grid of a temporal collection without a Time")
                    elif last is not None and not ct > last:
                        self.fail(f"{item}/{child.get('Name', '?')}", f"Time {ct} does not increase (after {last})")
                    else:
                        self.times.append(ct)
                    last = ct if ct is not None else last
                self.grid(item, child, ct if temporal else (time if time is not None else parent_time))
        else:
            self.uniform(item, grid)

    def run(self):
        try:
            root = ET.parse(self.xmf).getroot()
        except ET.ParseError as e:
            self.fail("XML", f"not well-formed: {e}")
            return
        except OSError as e:
            self.fail("XML", f"cannot read: {e.strerror}")
            return
        if root.tag != "Xdmf":
            self.fail("XML", f"the root element is <{root.tag}>, not <Xdmf>")
            return
        domains = root.findall("Domain")
        if not domains:
            self.fail("Xdmf", "no Domain")
        for domain in domains:
            for g in domain.findall("Grid"):
                self.grid("Domain", g)


def main(argv):
    if len(argv) != 2:
        print(__doc__.strip().splitlines()[2], file=sys.stderr)
        return 2
    c = Checker(argv[1])
    c.run()
    if c.failures:
        for f in c.failures:
            print(f"check_xdmf: FAIL: {argv[1]}: {f}", file=sys.stderr)
        print(f"check_xdmf: {len(c.failures)} failure(s) in {argv[1]}", file=sys.stderr)
        return 1
    span = f", t = {c.times[0]:g} .. {c.times[-1]:g}" if c.times else ""
    print(f"check_xdmf: OK: {argv[1]}: {len(c.times)} time steps{span}, {c.grids} grids, "
          f"{c.datasets} HDF5 datasets checked")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
