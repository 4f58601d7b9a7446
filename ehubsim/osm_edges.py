"""Convert an osmnx edge list (CSV with WKT geometry) into a SUMO network with netconvert.

    ehubsim build-net sumo_scenarios/dublin_cc/source/dcc_osm_edges.csv \
        sumo_scenarios/dublin_cc/dcc.net.xml.gz

Each CSV row is one directed edge u -> v (osmnx writes both directions of a two-way street, with
the geometry oriented from u to v). The conversion:

* junctions at the OSM nodes, edge shapes from the WKT (lon lat), projected to UTM by
  netconvert (``--proj.utm``) so that lon/lat inputs snap correctly;
* lanes per direction from ``lanes`` (a two-way street's count is split between directions;
  lists take their largest value), default 1;
* speed from ``maxspeed`` (km/h; lists take the first value), else a default by highway type;
* permissions by highway type: ``pedestrian`` and ``path`` are shared by pedestrians, bikes and
  scooters; ``cycleway`` is for bikes and scooters; every other type is a street for cars,
  bikes and scooters with a 2 m sidewalk for pedestrians; ``access=no`` keeps cars out;
* self-loops (u == v) are dropped; SUMO cannot build them.
"""

from __future__ import annotations

import ast
import csv
import gzip
import re
import subprocess
import tempfile
from collections.abc import Sequence
from pathlib import Path
from xml.sax.saxutils import quoteattr

#: default speed (km/h) by OSM highway type where ``maxspeed`` is missing
DEFAULT_KPH = {"secondary": 50, "secondary_link": 50, "tertiary": 50, "tertiary_link": 50,
               "unclassified": 30, "residential": 30, "living_street": 10, "service": 20,
               "pedestrian": 10, "path": 15, "cycleway": 25, "footway": 10}
STREET = "passenger taxi bus delivery emergency bicycle scooter"
NO_CARS = "bicycle scooter"
SHARED = "pedestrian bicycle scooter"

NETCONVERT_OPTIONS = ["--proj.utm", "--geometry.remove", "false", "--no-warnings",
                      "--output.street-names", "--output.original-names",
                      "--offset.disable-normalization", "false"]


def _point(text: str) -> tuple[float, float]:
    x, y = text.split()[:2]
    return float(x), float(y)


def _first(value: str) -> str:
    value = value.strip()
    if value.startswith("["):
        items = ast.literal_eval(value)
        return str(items[0]) if items else ""
    return value


def _max_number(value: str) -> float | None:
    value = value.strip()
    if not value:
        return None
    items = ast.literal_eval(value) if value.startswith("[") else [value]
    nums = [float(m.group()) for v in items for m in [re.match(r"\d+(\.\d+)?", str(v))] if m]
    return max(nums) if nums else None


def _highway(value: str) -> str:
    value = value.strip()
    if value.startswith("["):
        kinds = ast.literal_eval(value)
        # a merged edge: the most permissive kind decides (a street if any part is one)
        for kind in kinds:
            if kind not in ("pedestrian", "path", "cycleway", "footway"):
                return kind
        return kinds[0]
    return value


def plain_xml(rows: list[dict]) -> tuple[str, str]:
    """(nodes XML, edges XML) of the edge list."""
    nodes: dict[str, tuple[float, float]] = {}
    edges = []
    for r in rows:
        if r["u"] == r["v"]:
            continue
        coords = [_point(p) for p in r["geometry"].strip()[len("LINESTRING ("):-1].split(", ")]
        nodes.setdefault(r["u"], coords[0])
        nodes.setdefault(r["v"], coords[-1])
        kind = _highway(r["highway"])
        oneway = r["oneway"].strip() == "True"
        lanes_total = _max_number(r["lanes"])
        lanes = int(lanes_total) if lanes_total else 1
        if not oneway and lanes_total:
            lanes = max(1, lanes // 2)
        lanes = min(lanes, 4)
        kph = _max_number(_first(r["maxspeed"]) if r["maxspeed"].strip() else "")
        kph = kph or DEFAULT_KPH.get(kind, 30)
        access_no = _first(r["access"]) == "no" if r["access"].strip() else False
        attrs = {"id": f"{r['u']}_{r['v']}_{r['key']}", "from": r["u"], "to": r["v"],
                 "speed": f"{kph / 3.6:.2f}", "shape": " ".join(f"{x:.7f},{y:.7f}"
                                                               for x, y in coords)}
        if r["name"].strip():
            attrs["name"] = _first(r["name"])
        if kind in ("pedestrian", "path", "footway"):
            attrs.update(numLanes="1", allow=SHARED)
        elif kind == "cycleway":
            attrs.update(numLanes="1", allow=NO_CARS)
        else:
            attrs.update(numLanes=str(lanes), allow=NO_CARS if access_no else STREET,
                         sidewalkWidth="2.0")
        attrs["type"] = f"highway.{kind}"
        edges.append("  <edge " + " ".join(f"{k}={quoteattr(v)}" for k, v in attrs.items())
                     + "/>")
    node_xml = "<nodes>\n" + "\n".join(
        f'  <node id="{n}" x="{x:.7f}" y="{y:.7f}"/>' for n, (x, y) in sorted(nodes.items())
    ) + "\n</nodes>\n"
    return node_xml, "<edges>\n" + "\n".join(edges) + "\n</edges>\n"


def build_net(csv_path: str | Path, out: str | Path, options: Sequence[str] = ()) -> Path:
    """Write the SUMO network of the edge list ``csv_path`` to ``out`` (``.net.xml[.gz]``);
    ``options`` go to netconvert after ehubsim's own (e.g. ``--tls.guess``)."""
    csv_path, out = Path(csv_path), Path(out)
    with csv_path.open(newline="") as fh:
        rows = list(csv.DictReader(fh))
    node_xml, edge_xml = plain_xml(rows)
    with tempfile.TemporaryDirectory() as tmp:
        nod, edg = Path(tmp, "osm.nod.xml"), Path(tmp, "osm.edg.xml")
        nod.write_text(node_xml)
        edg.write_text(edge_xml)
        plain_out = Path(tmp, "net.net.xml")
        import sumolib  # netconvert found the way sumolib finds it (SUMO_HOME, the wheel)

        subprocess.run([sumolib.checkBinary("netconvert"), "-n", str(nod), "-e", str(edg),
                        "-o", str(plain_out),
                        *NETCONVERT_OPTIONS, *options], check=True, capture_output=True,
                       text=True)
        text = strip_header(plain_out.read_text())
    from .outputs import atomic

    with atomic(out, "wb") as raw:
        if out.suffix == ".gz":
            with gzip.GzipFile(fileobj=raw, mode="wb", mtime=0, filename="") as gz:
                gz.write(text.encode())
        else:
            raw.write(text.encode())
    return out


def strip_header(text: str) -> str:
    """Drop SUMO tools' 'generated on <date>' comments (and the paths in them), so that the
    same input always gives the same bytes."""
    return re.sub(r"<!-- generated on.*?-->\n\n?", "", text, flags=re.S)
