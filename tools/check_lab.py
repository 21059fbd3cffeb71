"""Check the four explorers live in JupyterLab, in headless chromium, the way a reader uses them.

Runs ``make notebooks`` (the .ipynb from the MyST sources), starts JupyterLab
(``.venv/bin/jupyter-lab``) on 127.0.0.1 at a free port with no token and no
password, with its settings, workspaces and runtime files in a temporary
directory, and drives Debian's chromium (``/usr/bin/chromium``) through
Playwright. No request may leave 127.0.0.1: others are aborted and recorded.

For each explorer notebook (``notebooks/<name>.ipynb``) it opens the notebook,
runs Run > Run All Cells from the menu, waits for the kernel to be idle and
every cell to be executed, finds the explorer (the first output holding an
ipywidgets Image) and records the image's src (a blob URL, new at each redraw)
and the status line, then moves one slider the way a reader does (focus its
handle and press ArrowRight, or type into its readout and press Enter) and
checks, once the kernel is idle again, that the readout reads the new value,
the image was redrawn and the status line names the new value. The deltoid
explorer's cusp angles are checked against equation (14) for the b, d, h it
prints; the path explorer's status must name the sample its frame slider
selects. For the path explorer it also presses Play, checks that the frame
advances and the kernel redraws each frame, and presses it again (Pause). The
offline player of each notebook (the second cell) must show a frame, its
buttons, and another frame after Pause and Next frame.

Any traceback in an output area, any ``error`` or ``stderr`` message from the
kernel (watched on the kernel's websocket, so a failure in a widget callback
is seen too), an "internal error" in a status line, a console error or a page
error fails the notebook. A screenshot of each notebook goes to
/tmp/labshots/<name>.png and one line per explorer is printed. The server is
always shut down; the exit status is nonzero on any failure.

Usage: ``.venv/bin/python tools/check_lab.py [--fast] [--no-make] [name ...]``
(``make lab-check``). ``--fast`` sets SYMMETRIC3RPR_UNDER_TEST=1
for the kernels (players with 6 frames instead of 30).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import urlparse

ROOT = Path(__file__).resolve().parents[1]
BIN = ROOT / ".venv" / "bin"
CHROMIUM = Path(os.environ.get("CHROMIUM", "/usr/bin/chromium"))
SHOTS = Path("/tmp/labshots")
HOST = "127.0.0.1"
SERVER_TIMEOUT_S = 60
KERNEL_TIMEOUT_MS = 120_000  # kernel start + Run All (the players render 30 frames each)
CHANGE_TIMEOUT_MS = 30_000  # a redraw after a slider move (the path explorer re-plans)
VIEWPORT = {"width": 1400, "height": 1000}
SETTINGS = {
    "@jupyterlab/docmanager-extension/plugin": {"autosave": False},
    "@jupyterlab/apputils-extension/notification": {"fetchNews": "false"},
}

# What to move in each explorer: (slider description, how, argument).
#   "keys": focus the noUiSlider handle and press ArrowRight `arg` times;
#   "type": type `arg` into the readout and press Enter.
#   then the slider's readout must read `readout` and the status line contain `status`
#   (the kernel has the new value), once the kernel is idle again.
EXPLORERS = {
    "deltoid_explorer": [("d", "keys", 3, "0.15", "d = 0.15"), ("b", "type", "0.8", "0.80", "b = 0.8")],
    "slice_explorer": [("ρ1²", "keys", 4, "1.20", "ρ1² = 1.2")],
    "assembly_mode_explorer": [("ψ (°)", "keys", 5, "50", "(50°")],
    # the frame slider shows sample frames[3] (the plan's samples, thinned to 120 at most);
    # a new goal re-plans and brings the frame back to 0.
    "path_explorer": [("sample", "keys", 3, "3", None), ("goal ψ (°)", "keys", 2, "47", "sample 1:")],
}


# ---------------------------------------------------------------- in the page
# The explorer: the first output area holding an ipywidgets Image (the second cell's
# output is the offline player, an HTML animation without widgets).
STATE_JS = r"""
(root) => {
  const img = root.querySelector("img.widget-image");
  const htmls = Array.from(root.querySelectorAll(".widget-html .widget-html-content"));
  const status = htmls.length ? htmls[htmls.length - 1].innerText : null;
  const readouts = {};
  for (const s of root.querySelectorAll(".widget-slider")) {
    const label = s.querySelector(".widget-label");
    const readout = s.querySelector(".widget-readout");
    if (label && readout) readouts[label.textContent.trim()] = readout.textContent.trim();
  }
  return {
    src: img ? img.getAttribute("src") : null,
    imgOk: img ? (img.complete && img.naturalWidth > 0) : false,
    imgSize: img ? [img.naturalWidth, img.naturalHeight] : null,
    status: status,
    readouts: readouts,
  };
}
"""

PROBLEMS_JS = r"""
() => {
  const problems = [];
  for (const el of document.querySelectorAll(".jp-OutputArea-output")) {
    const mime = el.getAttribute("data-mime-type") || "";
    const text = el.innerText || "";
    const plain = mime.startsWith("application/vnd.jupyter") || mime === "text/plain";
    if (mime.includes("error") || mime.includes("stderr") || (plain && /Traceback/.test(text))) {
      problems.push((mime || "output") + ": " + text.trim().slice(0, 300));
    }
  }
  return problems;
}
"""

BENIGN_AT_START = re.compile(
    r"^kernel stderr: No such comm( target registered: jupyter\.widget\.control|: [0-9a-f-]{32,36})\s*$"
)

CELLS_DONE_JS = r"""
() => {
  const prompts = Array.from(document.querySelectorAll(
    ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-CodeCell .jp-InputPrompt"));
  if (prompts.length === 0) return false;
  return prompts.every(p => /\[\d+\]/.test(p.textContent));
}
"""


@dataclass
class Result:
    name: str
    ok: bool = True
    steps: list = field(default_factory=list)
    failures: list = field(default_factory=list)
    seconds: dict = field(default_factory=dict)

    def fail(self, text):
        self.ok = False
        self.failures.append(text)

    def step(self, text):
        self.steps.append(text)


# ---------------------------------------------------------------- the server
def free_port():
    with socket.socket() as s:
        s.bind((HOST, 0))
        return s.getsockname()[1]


def start_server(tmp, fast):
    port = free_port()
    env = dict(os.environ)
    # Settings, workspaces, runtime files in a temporary directory: a reader's own
    # JupyterLab settings or a saved workspace do not change what is checked.
    for var in ("JUPYTER_CONFIG_DIR", "JUPYTER_RUNTIME_DIR"):
        env[var] = str(tmp / var.lower())
    env["JUPYTER_PLATFORM_DIRS"] = "1"
    env.pop("SYMMETRIC3RPR_UNDER_TEST", None)
    if fast:
        env["SYMMETRIC3RPR_UNDER_TEST"] = "1"
    cmd = [
        str(BIN / "jupyter-lab"),
        f"--ServerApp.ip={HOST}",
        f"--ServerApp.port={port}",
        "--ServerApp.port_retries=0",
        "--ServerApp.open_browser=False",
        f"--ServerApp.root_dir={ROOT}",
        "--IdentityProvider.token=",
        "--PasswordIdentityProvider.hashed_password=",
        "--PasswordIdentityProvider.password_required=False",
        "--LabApp.news_url=None",
        "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
        f"--LabApp.workspaces_dir={tmp / 'workspaces'}",
        f"--LabApp.user_settings_dir={tmp / 'settings'}",
        "--LabApp.extension_manager=readonly",  # the server queries no package index
    ]
    if os.geteuid() == 0:  # a container
        cmd.append("--ServerApp.allow_root=True")
    # JupyterLab's settings: no autosave (the checked notebooks are not rewritten), and
    # no first-run question about news (its toast would cover the explorer).
    for plugin, values in SETTINGS.items():
        path = tmp / "settings" / f"{plugin}.jupyterlab-settings"
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(values))
    log = open(tmp / "server.log", "w")
    proc = subprocess.Popen(
        cmd, cwd=ROOT, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True
    )
    url = f"http://{HOST}:{port}"
    deadline = time.monotonic() + SERVER_TIMEOUT_S
    while True:
        if proc.poll() is not None:
            raise RuntimeError(
                f"jupyter-lab exited with {proc.returncode}:\n" + (tmp / "server.log").read_text()[-3000:]
            )
        try:
            with urllib.request.urlopen(f"{url}/api/status", timeout=2) as response:
                if response.status == 200:
                    return proc, url
        except (urllib.error.URLError, ConnectionError, TimeoutError):
            pass
        if time.monotonic() > deadline:
            raise RuntimeError(f"jupyter-lab did not answer at {url} within {SERVER_TIMEOUT_S} s")
        time.sleep(0.3)


def stop_server(proc):
    if proc is None or proc.poll() is not None:
        return
    os.killpg(proc.pid, signal.SIGTERM)  # the server and its kernels (its own session)
    try:
        proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(timeout=5)


# ---------------------------------------------------------------- the browser
class Watch:
    """What the page does wrong: off-host requests, console and page errors, kernel errors."""

    def __init__(self):
        self.offsite, self.console, self.page_errors, self.kernel = [], [], [], []
        self.kernel_sockets = []
        self.messages = 0  # kernel messages read on the websocket
        self.offsite_total = 0
        self.requests = 0  # requests made by the page

    def attach(self, context, page):
        def route(route):
            host = urlparse(route.request.url).hostname
            self.requests += 1
            if host not in (HOST, None):
                self.offsite.append(route.request.url)
                return route.abort()
            return route.continue_()

        context.route("**/*", route)
        page.on("console", lambda m: self.console.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: self.page_errors.append(str(e)))
        page.on("websocket", self._on_websocket)

    def _on_websocket(self, ws):
        if "/api/kernels/" in ws.url:
            self.kernel_sockets.append(ws.url)
            ws.on("framereceived", self._on_frame)

    def _on_frame(self, payload):
        msg = _kernel_message(payload)
        if msg is None:
            return
        self.messages += 1
        kind, content = msg.get("header", {}).get("msg_type"), msg.get("content", {})
        if kind == "error":
            self.kernel.append(f"error: {content.get('ename')}: {content.get('evalue')}")
        elif kind == "stream" and content.get("name") == "stderr":
            self.kernel.append(f"stderr: {content.get('text', '')}")

    def take(self):
        """The problems seen since the last call, as a list of strings."""
        self.offsite_total += len(self.offsite)
        out = [f"request off {HOST} aborted: {u}" for u in self.offsite]
        out += [f"console error: {t}" for t in self.console]
        out += [f"page error: {t}" for t in self.page_errors]
        out += [f"kernel {t}" for t in self.kernel]
        self.offsite, self.console, self.page_errors, self.kernel = [], [], [], []
        return out


def _kernel_message(payload):
    """A kernel message from a websocket frame (a dict with header and content), or None.

    JupyterLab 4 speaks the ``v1.kernel.websocket.jupyter.org`` protocol: a binary
    frame is n (uint64 LE), n offsets, then channel, header, parent header,
    metadata, content and buffers; a text frame is the legacy JSON message.
    """
    try:
        if isinstance(payload, str):
            return json.loads(payload)
        n = int.from_bytes(payload[:8], "little")
        offsets = [int.from_bytes(payload[8 * (i + 1) : 8 * (i + 2)], "little") for i in range(n)]
        parts = [payload[offsets[i] : offsets[i + 1]] for i in range(n - 1)]
        if len(parts) < 5:
            return None
        return {"channel": parts[0].decode(), "header": json.loads(parts[1]), "content": json.loads(parts[4])}
    except (ValueError, UnicodeDecodeError, IndexError):
        return None


IDLE_JS = """() => {
  const ind = document.querySelector(".jp-NotebookPanel:not(.lm-mod-hidden) .jp-Notebook-ExecutionIndicator");
  const bar = document.querySelector("#jp-main-statusbar");
  return ind !== null && ind.getAttribute("data-status") === "idle"
    && bar !== null && /\\|\\s*Idle/.test(bar.innerText);
}"""


def wait_kernel(page, watch, timeout_ms):
    """The notebook's kernel is connected (its websocket is open) and idle."""
    deadline = time.monotonic() + timeout_ms / 1000
    while not watch.kernel_sockets:  # before, the indicator's "idle" is only its initial state
        if time.monotonic() > deadline:
            raise TimeoutError(f"no kernel websocket within {timeout_ms / 1000:.0f} s")
        page.wait_for_timeout(100)
    page.wait_for_function(IDLE_JS, timeout=max(1, int((deadline - time.monotonic()) * 1000)))


def wait_idle(page, timeout_ms):
    """The kernel is idle (toolbar and status bar) and every code cell has an execution count."""
    page.wait_for_function(f"() => ({CELLS_DONE_JS})() && ({IDLE_JS})()", timeout=timeout_ms)


def run_all(page):
    page.locator("#jp-MainMenu .lm-MenuBar-itemLabel", has_text=re.compile(r"^Run$")).click()
    page.get_by_role("menuitem", name="Run All Cells", exact=True).click()


def slider(root, description):
    label = root.page.locator(".widget-label", has_text=re.compile("^" + re.escape(description) + "$"))
    return root.locator(".widget-slider", has=label).first


def move(page, root, description, how, arg):
    """Move a slider as a reader does; return a description of what was done."""
    s = slider(root, description)
    if how == "keys":
        handle = s.locator(".noUi-handle").first
        handle.focus()
        for _ in range(arg):
            handle.press("ArrowRight")
        return f"{description!r}: focus handle, ArrowRight x{arg}"
    readout = s.locator(".widget-readout").first
    readout.click()
    page.keyboard.press("Control+A")
    page.keyboard.type(str(arg))
    page.keyboard.press("Enter")
    return f"{description!r}: type {arg} + Enter in the readout"


def state(root):
    return root.evaluate(STATE_JS)


def settle(page, root, timeout_s=CHANGE_TIMEOUT_MS / 1000):
    """The state once the kernel is idle and nothing changed for 0.6 s (all key presses handled)."""
    deadline = time.monotonic() + timeout_s
    last = state(root)
    while time.monotonic() < deadline:
        page.wait_for_timeout(600)
        now = state(root)
        if now == last and page.evaluate(IDLE_JS):
            return now
        last = now
    raise TimeoutError(f"the explorer did not settle within {timeout_s:.0f} s")


def check_notebook(browser, url, name, moves, result):
    context = browser.new_context(viewport=VIEWPORT)
    page = context.new_page()
    page.set_default_timeout(30_000)
    watch = Watch()
    watch.attach(context, page)
    t0 = time.monotonic()
    try:
        # ?reset: a fresh workspace, not the tabs of the notebooks checked before
        page.goto(f"{url}/lab/tree/notebooks/{name}.ipynb?reset", wait_until="load")
        page.locator(".jp-NotebookPanel .jp-Notebook").first.wait_for(state="visible")
        wait_kernel(page, watch, KERNEL_TIMEOUT_MS)
        result.seconds["open"] = time.monotonic() - t0
        # Before ipywidgets is imported, JupyterLab's widget manager asks the kernel for
        # its widgets on a "jupyter.widget.control" comm; the kernel's "No such comm ..."
        # lines on stderr are expected then, and only then.
        for text in watch.take():
            if not BENIGN_AT_START.search(text):
                result.fail(text)
        t1 = time.monotonic()
        run_all(page)
        wait_idle(page, KERNEL_TIMEOUT_MS)
        result.seconds["run_all"] = time.monotonic() - t1
        result.step("Run > Run All Cells")
        root = page.locator(".jp-OutputArea-output", has=page.locator("img.widget-image")).first
        root.wait_for(state="visible", timeout=CHANGE_TIMEOUT_MS)
        page.wait_for_function(
            "(r) => { const i = r.querySelector('img.widget-image');"
            " return i && i.complete && i.naturalWidth > 0; }",
            arg=root.element_handle(),
            timeout=CHANGE_TIMEOUT_MS,
        )
        before = state(root)
        result.step(f"explorer shown: image {before['imgSize']}, status {_short(before['status'])!r}")
        check = {"deltoid_explorer": cusp_angle_mismatch, "path_explorer": path_sample_mismatch}.get(name)
        if check and check(before):
            result.fail(f"as first shown: {check(before)}")
        if not before["src"] or not before["src"].startswith(("blob:", "data:")):
            result.fail(f"explorer image src is not a blob/data URL: {before['src']!r}")
        for description, how, arg, readout, status in moves:
            t2 = time.monotonic()
            done = move(page, root, description, how, arg)
            changed = _wait_change(page, root, before, description)
            after = settle(page, root)
            dt = time.monotonic() - t2
            result.seconds[f"move {description}"] = dt
            what = _diff(before, after, description)
            result.step(f"{done} -> {what} ({dt:.1f} s)")
            if not changed:
                result.fail(f"moving {description!r} changed neither the image nor the status")
            if not after["imgOk"]:
                result.fail(f"after moving {description!r} the image does not load")
            if after["readouts"].get(description) != readout:
                result.fail(
                    f"moving {description!r}: readout {after['readouts'].get(description)!r}, "
                    f"expected {readout!r}"
                )
            if name == "deltoid_explorer" and cusp_angle_mismatch(after):
                result.fail(f"moving {description!r}: {cusp_angle_mismatch(after)}")
            if name == "path_explorer" and path_sample_mismatch(after):
                result.fail(f"moving {description!r}: {path_sample_mismatch(after)}")
            if status is not None and status not in (after["status"] or ""):
                result.fail(
                    f"moving {description!r}: the status line does not contain {status!r}: "
                    f"{after['status']!r}"
                )
            before = after
        if name == "path_explorer":
            _play(page, root, before, result)
        _check_player(page, result)
        for text in page.evaluate(PROBLEMS_JS):
            result.fail(f"output: {text}")
        status = state(root)["status"] or ""
        if "internal error" in status:
            result.fail(f"status line: {status!r}")
        root.scroll_into_view_if_needed()
        SHOTS.mkdir(parents=True, exist_ok=True)
        page.screenshot(path=str(SHOTS / f"{name}.png"))
        _shutdown_kernels(page)
    except Exception as exc:  # a timeout or a missing element: the notebook fails
        result.fail(f"{type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}")
        try:
            SHOTS.mkdir(parents=True, exist_ok=True)
            page.screenshot(path=str(SHOTS / f"{name}.png"))
        except Exception:  # noqa: BLE001 - best effort
            pass
    finally:
        problems = watch.take()
        for text in problems:
            result.fail(text)
        result.step(
            f"watched {watch.requests} requests (all to {HOST}: {not watch.offsite_total}) and "
            f"{watch.messages} kernel messages; {len(problems)} problems at the end"
        )
        context.close()
        result.seconds["total"] = time.monotonic() - t0


def _wait_change(page, root, before, description):
    try:
        page.wait_for_function(
            """([r, src, status, name, readout]) => {
              const i = r.querySelector('img.widget-image');
              const h = Array.from(r.querySelectorAll('.widget-html .widget-html-content'));
              const st = h.length ? h[h.length - 1].innerText : null;
              return i && i.complete && i.naturalWidth > 0 && (i.getAttribute('src') !== src || st !== status);
            }""",
            arg=[
                root.element_handle(),
                before["src"],
                before["status"],
                description,
                before["readouts"].get(description),
            ],
            timeout=CHANGE_TIMEOUT_MS,
        )
        return True
    except Exception:  # noqa: BLE001 - a timeout: nothing changed
        return False


def _diff(before, after, description):
    parts = [f"readout {before['readouts'].get(description)} -> {after['readouts'].get(description)}"]
    parts.append("image src changed" if after["src"] != before["src"] else "image src SAME")
    old = (before["status"] or "").split("\n")
    new = (after["status"] or "").split("\n")
    changed = [line for line in new if line not in old]
    if changed:
        parts.append("status now " + " | ".join(repr(_short(line, 90)) for line in changed))
    else:
        parts.append("status same")
    return ", ".join(parts)


def _short(text, n=70):
    text = " | ".join((text or "").split("\n"))
    return text if len(text) <= n else text[: n - 3] + "..."


def cusp_angle_mismatch(st):
    """Whether the deltoid explorer's cusp angles solve equation (14) for its b, d, h, or why not.

    Equation (14): tan(3 psi) = (d^2 - b d - h^2) / ((b - 2 d) h), i.e.
    (b - 2d) h sin(3 psi) = (d^2 - b d - h^2) cos(3 psi): three angles 60 degrees apart.
    The values are read from the status line (b, d, h as printed, angles to 0.01 degree).
    """
    import numpy as np

    text = st["status"] or ""
    geometry = re.search(r"b = (\S+), d = (\S+), h = (\S+?):", text)
    angles = re.search(r"cusp angles ψ = ([-\d.°, ]+)", text)
    if not (geometry and angles):
        return f"cannot read b, d, h and the cusp angles from the status {text!r}"
    b, d, h = (float(v) for v in geometry.groups())
    psi = np.radians([float(v) for v in re.findall(r"-?\d+\.\d+", angles.group(1))])
    num, den = d * d - b * d - h * h, (b - 2 * d) * h
    residual = np.abs(den * np.sin(3 * psi) - num * np.cos(3 * psi)) / np.hypot(num, den)
    spacing = np.degrees(np.diff(np.sort(psi)))
    if len(psi) != 3 or residual.max() > 1e-3 or not np.allclose(spacing, 60.0, atol=0.02):
        return (
            f"cusp angles {np.degrees(psi).round(2).tolist()} do not solve equation (14) for "
            f"b, d, h = {b:g}, {d:g}, {h:g} (residual {residual.max():.2g})"
        )
    return None


def path_sample_mismatch(st):
    """Whether the path explorer's status names the sample its frame slider selects, or why not.

    The explorer shows the plan's samples thinned to at most 120 frames,
    ``unique(round(linspace(0, n - 1, min(n, 120))))``; frame f shows sample
    ``frames[f] + 1`` (counted from 1) in the status line.
    """
    import numpy as np

    text = st["status"] or ""
    total = re.search(r"(\d+) samples", text)
    shown = re.search(r"^sample (\d+):", text, flags=re.MULTILINE)
    frame = st["readouts"].get("sample")
    if not (total and shown and frame is not None and frame.lstrip("-").isdigit()):
        return f"cannot read the sample from status {text!r} and readout {frame!r}"
    n = int(total.group(1))
    frames = np.unique(np.round(np.linspace(0, n - 1, min(n, 120))).astype(int))
    expected = int(frames[min(int(frame), len(frames) - 1)]) + 1
    if int(shown.group(1)) != expected:
        return f"frame {frame} of {n} samples should show sample {expected}, status shows {shown.group(1)}"
    return None


def _play(page, root, before, result):
    """Press Play: the sample (frame) must advance and the kernel redraw; then press it again (Pause)."""
    play = root.locator(".widget-play button").first
    t = time.monotonic()
    start = before["readouts"].get("sample")
    play.click()
    seen = [(start, before["src"], _sample_line(before))]
    deadline = time.monotonic() + 6.0
    while time.monotonic() < deadline and len({x[2] for x in seen}) < 6:
        page.wait_for_timeout(200)
        s = state(root)
        seen.append((s["readouts"].get("sample"), s["src"], _sample_line(s)))
    play.click()  # while playing, the first button is Pause
    end = settle(page, root)
    frames = [x[0] for x in seen]
    result.seconds["play"] = time.monotonic() - t
    result.step(
        f"Play pressed: frame readout went {' '.join(dict.fromkeys(frames))}; "
        f"{len({x[1] for x in seen})} distinct images, {len({x[2] for x in seen})} distinct "
        f"'sample k:' lines; Play pressed again (pause) at frame {end['readouts'].get('sample')}: "
        f"{end['status'].splitlines()[-1] if end['status'] else ''!r}"
    )
    if len({x[0] for x in seen}) < 3 or len({x[1] for x in seen}) < 3 or len({x[2] for x in seen}) < 3:
        result.fail(
            f"Play: the frame did not advance in the kernel (frames {frames}, "
            f"{len({x[1] for x in seen})} images, {len({x[2] for x in seen})} status lines)"
        )
    if end["readouts"].get("sample") in (None, "0"):
        result.fail(f"Play then Pause: frame {end['readouts'].get('sample')!r} (expected > 0)")
    mismatch = path_sample_mismatch(end)
    if mismatch:
        result.fail(f"after Pause: {mismatch}")


def _sample_line(st):
    lines = [line for line in (st["status"] or "").splitlines() if line.startswith("sample ")]
    return lines[-1] if lines else None


PLAYER_JS = r"""
() => {
  const outs = Array.from(document.querySelectorAll(
    '.jp-NotebookPanel:not(.lm-mod-hidden) .jp-Cell .jp-OutputArea-output'));
  for (const o of outs) {
    if (o.querySelector('img.widget-image')) continue;
    const img = o.querySelector('img');
    if (!img) continue;
    return {ok: img.complete && img.naturalWidth > 0, w: img.naturalWidth,
            src: img.getAttribute('src').slice(-200), buttons: o.querySelectorAll('button').length};
  }
  return null;
}
"""


def _check_player(page, result):
    """The offline player (the second cell): a frame, its buttons; Next frame shows another frame."""
    info = page.evaluate(PLAYER_JS)
    if info is None:
        result.fail("player: no image in the second cell's output")
        return
    if not info["ok"] or info["buttons"] < 9:
        result.fail(
            f"player: image shown {info['ok']}, {info['buttons']} buttons (matplotlib's jshtml has 9)"
        )
        return
    # pause it first (it plays on load), then step
    out = page.locator(".jp-OutputArea-output", has=page.locator('button[title="Next frame"]')).first
    out.locator('button[title="Pause"]').click()
    before = page.evaluate(PLAYER_JS)["src"]
    out.locator('button[title="Next frame"]').click()
    page.wait_for_timeout(200)
    after = page.evaluate(PLAYER_JS)["src"]
    result.step(
        f"player shown: frame {info['w']} px wide, {info['buttons']} buttons; "
        f"Pause then Next frame: {'another frame' if after != before else 'SAME frame'}"
    )
    if after == before:
        result.fail("player: Next frame did not change the frame")


def _shutdown_kernels(page):
    """Shut down this notebook's kernel through the REST API (with the page's XSRF cookie)."""
    page.evaluate("""async () => {
      const xsrf = (document.cookie.match(/_xsrf=([^;]+)/) || [])[1] || '';
      const sessions = await (await fetch('/api/sessions')).json();
      for (const s of sessions) {
        await fetch('/api/sessions/' + s.id, {method: 'DELETE', headers: {'X-XSRFToken': decodeURIComponent(xsrf)}});
      }
    }""")


# ---------------------------------------------------------------- main
def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help=f"explorers to check (default: all of {list(EXPLORERS)})")
    parser.add_argument("--fast", action="store_true", help="SYMMETRIC3RPR_UNDER_TEST=1 for the kernels")
    parser.add_argument("--no-make", action="store_true", help="do not run `make notebooks`")
    args = parser.parse_args(argv)
    names = args.names or list(EXPLORERS)
    unknown = [n for n in names if n not in EXPLORERS]
    if unknown:
        parser.error(f"unknown explorers {unknown}; known: {list(EXPLORERS)}")
    if not CHROMIUM.exists():
        print(f"FAIL: {CHROMIUM} not found", file=sys.stderr)
        return 2
    t0 = time.monotonic()
    if not args.no_make:
        subprocess.run(["make", "--no-print-directory", "notebooks"], cwd=ROOT, check=True)
    missing = [n for n in names if not (ROOT / "notebooks" / f"{n}.ipynb").is_file()]
    if missing:
        print(f"FAIL: notebooks missing after `make notebooks`: {missing}", file=sys.stderr)
        return 1

    from playwright.sync_api import sync_playwright

    SHOTS.mkdir(parents=True, exist_ok=True)
    for name in names:
        (SHOTS / f"{name}.png").unlink(missing_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix="check_lab-"))
    proc = None
    results = []
    try:
        proc, url = start_server(tmp, args.fast)
        print(f"JupyterLab at {url} (started in {time.monotonic() - t0:.1f} s)")
        with sync_playwright() as p:
            browser = p.chromium.launch(
                executable_path=str(CHROMIUM),
                args=["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"],
            )
            try:
                for name in names:
                    result = Result(name)
                    check_notebook(browser, url, name, EXPLORERS[name], result)
                    results.append(result)
                    _print(result)
            finally:
                browser.close()
    finally:
        stop_server(proc)
        log = tmp / "server.log"
        if log.is_file():
            shutil.copy(log, SHOTS / "server.log")
        shutil.rmtree(tmp, ignore_errors=True)
    ok = len(results) == len(names) and all(r.ok for r in results)
    print(
        f"{'OK' if ok else 'FAIL'}: {sum(r.ok for r in results)}/{len(names)} explorers "
        f"work in JupyterLab ({time.monotonic() - t0:.0f} s); screenshots and server.log "
        f"in {SHOTS}/"
    )
    return 0 if ok else 1


def _print(result):
    times = ", ".join(f"{k} {v:.1f} s" for k, v in result.seconds.items())
    print(f"{'PASS' if result.ok else 'FAIL'} {result.name}: {times}")
    for step in result.steps:
        print(f"    {step}")
    for failure in result.failures:
        print(f"    FAILURE: {failure}")


if __name__ == "__main__":
    sys.exit(main())
