#!/usr/bin/env python3
"""Tests of the feature-lines filter plugin against the real MeshLab 2020.09.

Every case runs the program from a private prefix (scripts/meshlab_prefix.sh) under
"xvfb-run -a", because meshlabserver needs an X display and OpenGL even in batch use.

  meshlab_tests.py dump   --prefix P --mlx M --work W
  meshlab_tests.py sample --prefix P --mlx M --work W --cloud C.ply --cli CLI
                          --checker CHECK --mesh MESH --count N
  meshlab_tests.py paper  --prefix P --mlx M --work W --cloud C.ply --cli CLI
                          --checker CHECK --mesh MESH --count N
  meshlab_tests.py bad    --prefix P --mlx M --work W
  meshlab_tests.py gui    --prefix P --work W --plugin PLUGIN.so [--cloud C.ply]

MeshLab's settings go to a private XDG_CONFIG_HOME under --work, not the user's.
Exit status 0 when the case passes; every failed check is printed with its reason.
"""

import argparse
import os
import re
import signal
import struct
import subprocess
import sys
import time
import xml.etree.ElementTree as ET

# The filter a case runs is the one its script names (samples/feature_lines.mlx: the basic
# filter; samples/feature_lines_all_parameters.mlx: the one with every parameter).
TYPE_NAMES = {"RichInt": "Int", "RichFloat": "Float", "RichBool": "Bool",
              "RichEnum": "Enum", "RichAbsPerc": "AbsPerc"}

failures = []


def check(ok, message):
    print(("PASS " if ok else "FAIL ") + message, flush=True)
    if not ok:
        failures.append(message)
    return ok


def finish():
    if failures:
        print("%d check(s) failed" % len(failures))
        return 1
    print("all checks passed")
    return 0


def meshlabserver(prefix, args, work, log_name, timeout=600):
    """Runs meshlabserver; returns (exit status, log text). Negative status: a signal."""
    cmd = ["xvfb-run", "-a", os.path.join(prefix, "bin", "meshlabserver")] + args
    print("$ " + " ".join(cmd), flush=True)
    proc = subprocess.run(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                          timeout=timeout)
    text = proc.stdout.decode("utf-8", "replace")
    with open(os.path.join(work, log_name), "w") as f:
        f.write(text)
    return proc.returncode, text


def signal_status(status):
    """The signal that ended a run: directly (negative status) or as a shell's 128+n."""
    if status < 0:
        return -status
    if 128 < status < 128 + 65:
        return status - 128
    return 0


def mlx_filter(path):
    """The name of the one filter of a script, and its parameters' attributes."""
    root = ET.parse(path).getroot()
    filters = list(root.iter("filter"))
    if len(filters) != 1:
        raise SystemExit("%s: expected one <filter>" % path)
    return filters[0].get("name"), [p.attrib for p in filters[0].iter("Param")]


def mlx_parameters(path):
    return mlx_filter(path)[1]


def case_dump(a):
    dump = os.path.join(a.work, "filters_dump.html")
    if os.path.exists(dump):
        os.remove(dump)
    status, log = meshlabserver(a.prefix, ["-d", dump], a.work, "dump.log", timeout=120)
    check(status == 0, "meshlabserver -d exits with 0 (got %d)" % status)
    if not check(os.path.exists(dump), "meshlabserver wrote the dump"):
        return finish()
    text = open(dump, encoding="utf-8", errors="replace").read()
    # Sections look like "\section f12 NAME \n\n INFO\n<H2> Parameters </h2>\n<TABLE>..."
    sections = re.split(r"\n\\section f\d+ ", text)
    FILTER = mlx_filter(a.mlx)[0]
    ours = [s for s in sections if s.startswith(FILTER + " \n")]
    if not check(len(ours) == 1, "the dump lists the filter '%s' once (found %d)"
                 % (FILTER, len(ours))):
        return finish()
    rows = re.findall(r"<TR><TD> \\c (\S+)  </TD> <TD> (.*?) </TD> <TD><i> (.*?) -- </i></TD> </TR>",
                      ours[0])
    expected = mlx_parameters(a.mlx)
    check(len(rows) == len(expected), "the filter has %d parameters, as many as %s lists (%d)"
          % (len(rows), os.path.basename(a.mlx), len(expected)))
    for row, param in zip(rows, expected):
        name = param.get("name")
        check(row[0] == TYPE_NAMES.get(param.get("type")),
              "parameter %s: type %s matches the script's %s" % (name, row[0], param.get("type")))
        check(row[1] == param.get("description"),
              "parameter %s: description '%s' matches the script" % (name, row[1]))
        check(row[2] == param.get("tooltip") and len(row[2]) > 20,
              "parameter %s: has a tooltip, the script's" % name)
    return finish()


def case_sample(a):
    out = os.path.join(a.work, "meshlab_lines.obj")
    cli_out = os.path.join(a.work, "cli_lines.obj")
    for f in (out, cli_out):
        if os.path.exists(f):
            os.remove(f)
    status, log = meshlabserver(a.prefix, ["-i", a.cloud, "-s", a.mlx, "-o", out, "-l", "x"],
                                a.work, "sample.log")
    print(log)
    check(status == 0, "meshlabserver applies the sample script (exit %d)" % status)
    check(os.path.exists(out), "meshlabserver wrote %s" % out)
    check("Table 1" in log and "Table 2" in log, "the log holds the paper's Tables 1 and 2")
    check(re.search(r"line vertices, \d+ line edges in layer 'Feature lines'", log) is not None,
          "the log reports the new layer 'Feature lines'")
    cmd = [a.cli, a.cloud, "-o", cli_out]
    print("$ " + " ".join(cmd), flush=True)
    cli = subprocess.run(cmd, cwd=a.work, timeout=600)
    check(cli.returncode == 0 and os.path.exists(cli_out),
          "the command-line program writes %s (exit %d)" % (cli_out, cli.returncode))
    if failures:
        return finish()
    # The criteria of the library's fandisk end-to-end tests (tests/test_end_to_end.cpp).
    cmd = [a.checker, "--mesh", a.mesh, "--count", str(a.count), "--lines", out,
           "--same-as", cli_out, "--dihedral", "30", "--tau", "2", "--min-recall", "0.9",
           "--min-precision", "0.95", "--vertex-dihedral", "20", "--max-distance", "2"]
    print("$ " + " ".join(cmd), flush=True)
    checked = subprocess.run(cmd, cwd=a.work, timeout=600)
    check(checked.returncode == 0, "the lines meet the geometric checks and equal the CLI's")

    # The README's MeshLab facts: the program's PLY (vertex and edge elements) opens in
    # MeshLab with every edge; MeshLab saves edges as DXF but reports a failure.
    edges = count_obj_edges(out)
    cli_ply = os.path.join(a.work, "cli_lines.ply")
    from_ply = os.path.join(a.work, "from_cli_ply.obj")
    subprocess.run([a.cli, a.cloud, "-o", cli_ply], cwd=a.work, timeout=600,
                   stdout=subprocess.DEVNULL)
    status, log = meshlabserver(a.prefix, ["-i", cli_ply, "-o", from_ply], a.work, "ply.log")
    check(status == 0 and os.path.exists(from_ply) and count_obj_edges(from_ply) == edges,
          "MeshLab opens the program's PLY lines with all %d edges (got %d)"
          % (edges, count_obj_edges(from_ply) if os.path.exists(from_ply) else -1))
    # The crease angle of every line vertex: the program's PLY property crease_angle and
    # the MeshLab layer's per-vertex quality (saved with -m vq) are the same, vertex by vertex.
    quality_ply = os.path.join(a.work, "meshlab_lines_quality.ply")
    status, log = meshlabserver(a.prefix, ["-i", a.cloud, "-s", a.mlx, "-o", quality_ply, "-l", "x",
                                           "-m", "vq"], a.work, "quality.log")
    angles = read_ply_vertex_property(cli_ply, "crease_angle")
    quality = read_ply_vertex_property(quality_ply, "quality") if status == 0 else None
    check(angles is not None and len(angles) == ply_vertex_count(cli_ply) and len(angles) > 0
          and all(0 <= x <= 180 for x in angles),
          "the program's PLY gives every line vertex a crease angle in [0, 180] degrees")
    check(quality is not None and angles is not None and len(quality) == len(angles)
          and all(abs(q - c) <= 1e-3 * max(1.0, abs(c)) for q, c in zip(quality, angles)),
          "the MeshLab layer's vertex quality is the crease angle of the program's PLY")
    dxf = os.path.join(a.work, "meshlab_lines.dxf")
    status, log = meshlabserver(a.prefix, ["-i", out, "-o", dxf], a.work, "dxf.log")
    check("Failed saving" in log and os.path.exists(dxf)
          and open(dxf).read().count("\nLINE\n") == edges,
          "MeshLab writes the %d edges as DXF LINEs yet says 'Failed saving' (README)" % edges)
    return finish()


PLY_FORMATS = {"char": "b", "int8": "b", "uchar": "B", "uint8": "B", "short": "h", "int16": "h",
               "ushort": "H", "uint16": "H", "int": "i", "int32": "i", "uint": "I",
               "uint32": "I", "float": "f", "float32": "f", "double": "d", "float64": "d"}


def read_ply_header(path):
    """(format, elements [(name, count, [(type, name)])], offset of the data)."""
    with open(path, "rb") as f:
        data = f.read()
    end = data.find(b"end_header\n")
    if not data.startswith(b"ply") or end < 0:
        return None, [], 0, data
    fmt, elements = None, []
    for line in data[:end].decode("ascii", "replace").splitlines():
        words = line.split()
        if not words:
            continue
        if words[0] == "format":
            fmt = words[1]
        elif words[0] == "element":
            elements.append((words[1], int(words[2]), []))
        elif words[0] == "property" and elements:
            elements[-1][2].append(tuple(words[1:]))
    return fmt, elements, end + len("end_header\n"), data


def read_ply_vertex_property(path, name):
    """The values of one scalar vertex property of a PLY (ASCII or binary little endian),
    or None when the file or the property is missing."""
    if not os.path.exists(path):
        return None
    fmt, elements, offset, data = read_ply_header(path)
    if not elements or elements[0][0] != "vertex":
        return None
    _, count, properties = elements[0]
    names = [p[-1] for p in properties]
    if name not in names or any(p[0] == "list" for p in properties):
        return None
    column = names.index(name)
    if fmt == "ascii":
        rows = data[offset:].decode("ascii", "replace").splitlines()[:count]
        return [float(r.split()[column]) for r in rows]
    if fmt != "binary_little_endian":
        return None
    record = struct.Struct("<" + "".join(PLY_FORMATS[p[0]] for p in properties))
    return [record.unpack_from(data, offset + i * record.size)[column] for i in range(count)]


def ply_vertex_count(path):
    """The vertex count of a PLY."""
    _, elements, _, _ = read_ply_header(path)
    return elements[0][1] if elements and elements[0][0] == "vertex" else -1


def case_paper(a):
    """The filter with "The paper's method" on (samples/feature_lines_paper.mlx) gives the
    lines of the program's --paper: the plugin only switches to the library's preset."""
    out = os.path.join(a.work, "meshlab_paper_lines.obj")
    cli_out = os.path.join(a.work, "cli_paper_lines.obj")
    for f in (out, cli_out):
        if os.path.exists(f):
            os.remove(f)
    status, log = meshlabserver(a.prefix, ["-i", a.cloud, "-s", a.mlx, "-o", out, "-l", "x"],
                                a.work, "paper.log")
    check(status == 0 and os.path.exists(out),
          "meshlabserver applies the paper script (exit %d)" % status)
    cli = subprocess.run([a.cli, a.cloud, "--paper", "-o", cli_out], cwd=a.work, timeout=600)
    check(cli.returncode == 0 and os.path.exists(cli_out), "the program's --paper writes %s" % cli_out)
    if failures:
        return finish()
    # Same lines; the paper's G_clean still lies along the fandisk's creases, loosely.
    cmd = [a.checker, "--mesh", a.mesh, "--count", str(a.count), "--lines", out,
           "--same-as", cli_out, "--dihedral", "30", "--tau", "2", "--min-recall", "0.5",
           "--min-precision", "0.5", "--vertex-dihedral", "20", "--max-distance", "1000"]
    print("$ " + " ".join(cmd), flush=True)
    checked = subprocess.run(cmd, cwd=a.work, timeout=600)
    check(checked.returncode == 0, "the paper script's lines equal those of --paper")
    return finish()


def count_obj_edges(path):
    """Edges of an OBJ's l records ("l a b c" is two edges)."""
    count = 0
    with open(path) as f:
        for line in f:
            if line.startswith("l "):
                count += len(line.split()) - 2
    return count


def write_ascii_ply(path, points):
    with open(path, "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\n" % len(points))
        f.write("property float x\nproperty float y\nproperty float z\nend_header\n")
        for p in points:
            f.write("%.6f %.6f %.6f\n" % p)


def case_bad(a):
    FILTER = mlx_filter(a.mlx)[0]
    FAILED_PREFIX = FILTER + " failed: "
    inputs = {
        "empty": [],
        "five_points": [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1), (1, 1, 1)],
        "collinear": [(0.01 * i, 0.02 * i, -0.005 * i) for i in range(400)],
    }
    for name, points in inputs.items():
        ply = os.path.join(a.work, "bad_%s.ply" % name)
        out = os.path.join(a.work, "bad_%s_lines.obj" % name)
        write_ascii_ply(ply, points)
        if os.path.exists(out):
            os.remove(out)
        status, log = meshlabserver(a.prefix, ["-i", ply, "-s", a.mlx, "-o", out, "-l", "x"],
                                    a.work, "bad_%s.log" % name, timeout=300)
        reasons = [l for l in log.splitlines() if FAILED_PREFIX in l]
        print("  %s: exit %d; reason: %s" % (name, status, reasons[0] if reasons else "(none)"))
        check(status != 0 and signal_status(status) == 0,
              "%s: meshlabserver fails without a crash (exit %d, no signal)" % (name, status))
        check(bool(reasons), "%s: the log gives the filter's reason" % name)
        check("Problem with filter: " + FILTER in log, "%s: meshlabserver reports the failure" % name)
        check(not os.path.exists(out), "%s: nothing was written" % name)
    # A value out of range is refused by the library's check, under the dialog's label.
    cloud = os.path.join(a.work, "bad_plane_ok.ply")
    write_ascii_ply(cloud, [(0.05 * i, 0.05 * j, 0.0) for i in range(20) for j in range(20)])
    script = os.path.join(a.work, "bad_angle.mlx")
    text = open(a.mlx).read()
    text, count = re.subn(r'(name="MinCreaseAngleDegrees" type="RichFloat" value=")[^"]*"',
                          r'\g<1>400"', text)
    check(count == 1, "the script has the parameter MinCreaseAngleDegrees")
    open(script, "w").write(text)
    out = os.path.join(a.work, "bad_angle_lines.obj")
    status, log = meshlabserver(a.prefix, ["-i", cloud, "-s", script, "-o", out, "-l", "x"],
                                a.work, "bad_angle.log", timeout=300)
    reasons = [l for l in log.splitlines() if FAILED_PREFIX in l]
    print("  angle 400: exit %d; reason: %s" % (status, reasons[0] if reasons else "(none)"))
    check(status != 0 and signal_status(status) == 0,
          "angle 400: meshlabserver fails without a crash (exit %d)" % status)
    check(any("'Min crease angle (deg)' must be in [0, 90], got 400" in r for r in reasons),
          "angle 400: the reason names the parameter and its range")
    return finish()


def descendants(pid):
    """All processes below pid, from /proc."""
    children = {}
    for entry in os.listdir("/proc"):
        if not entry.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % entry) as f:
                fields = f.read().rsplit(")", 1)[1].split()
            children.setdefault(int(fields[1]), []).append(int(entry))
        except (OSError, IndexError):
            pass
    out, todo = [], [pid]
    while todo:
        for c in children.get(todo.pop(), []):
            out.append(c)
            todo.append(c)
    return out


def case_gui(a):
    exe = os.path.join(a.prefix, "bin", "meshlab")
    cmd = ["xvfb-run", "-a", "-s", "-screen 0 1280x900x24", exe] + ([a.cloud] if a.cloud else [])
    print("$ " + " ".join(cmd), flush=True)
    log_path = os.path.join(a.work, "gui.log")
    with open(log_path, "w") as log:
        proc = subprocess.Popen(cmd, cwd=a.work, stdout=log, stderr=subprocess.STDOUT,
                                start_new_session=True)
    plugin = os.path.realpath(a.plugin)
    loaded = False
    deadline = time.time() + a.seconds
    while time.time() < deadline and proc.poll() is None:
        for pid in descendants(proc.pid):
            try:
                exe_path = os.path.realpath("/proc/%d/exe" % pid)
                if exe_path == os.path.realpath(exe):
                    with open("/proc/%d/maps" % pid) as f:
                        loaded = loaded or plugin in f.read()
            except OSError:
                pass
        time.sleep(0.5)
    alive = proc.poll() is None
    if alive:
        os.killpg(proc.pid, signal.SIGTERM)  # our own session: xvfb-run, Xvfb and meshlab
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    print(open(log_path, errors="replace").read()[-3000:])
    check(alive, "the MeshLab GUI is still running after %g s (exit %s)"
          % (a.seconds, "none" if alive else proc.returncode))
    check(loaded, "the MeshLab GUI process has %s loaded" % os.path.basename(plugin))
    return finish()


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("case", choices=["dump", "sample", "paper", "bad", "gui"])
    parser.add_argument("--prefix", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--mlx")
    parser.add_argument("--cloud")
    parser.add_argument("--cli")
    parser.add_argument("--checker")
    parser.add_argument("--mesh")
    parser.add_argument("--count", type=int)
    parser.add_argument("--plugin")
    parser.add_argument("--seconds", type=float, default=8.0)
    a = parser.parse_args()
    os.makedirs(a.work, exist_ok=True)
    os.environ["XDG_CONFIG_HOME"] = os.path.join(os.path.abspath(a.work), "config")
    for name in ("work", "prefix", "mlx", "cloud", "cli", "checker", "mesh", "plugin"):
        if getattr(a, name):
            setattr(a, name, os.path.abspath(getattr(a, name)))
    return {"dump": case_dump, "sample": case_sample, "paper": case_paper, "bad": case_bad, "gui": case_gui}[a.case](a)


if __name__ == "__main__":
    sys.exit(main())
