#!/usr/bin/env python3
"""Loads a local HTML page in headless Chromium and checks it the way a reader would see it.

Speaks the Chrome DevTools protocol over a WebSocket (a minimal client on the standard
library; no packages). Problems reported:
  - console errors (console.error / console.assert), uncaught exceptions, browser log entries
    of level error (a resource that failed to load, a blocked script, ...);
  - failed loads (Network.loadingFailed) and a failed navigation;
  - every <img> that is not complete, has naturalWidth 0 or whose decode() rejects;
  - every local PNG an <img> shows that is not a complete, valid PNG (CRCs, IEND, all rows):
    Chromium shows a truncated PNG as far as it goes, with naturalWidth > 0 and decode()
    resolving, so the browser alone does not catch it;
  - with --expect-images N: a number of <img> elements other than N.
Writes a full-page PNG screenshot with --screenshot.

Exit codes: 0 the page is clean, 10 problems were found (listed on stdout, one per line,
starting with "PROBLEM:"), 3 the check itself could not run (browser did not start, protocol
error, timeout). Tests treat anything but 0 and 10 as a broken harness, so a negative check
cannot pass because the browser crashed.

Usage: check_html_page.py --chromium PATH PAGE.html [--expect-images N] [--screenshot OUT.png]
"""

import argparse
import base64
import hashlib
import json
import os
import pathlib
import shutil
import socket
import struct
import subprocess
import sys
import tempfile
import time
import urllib.parse
import urllib.request
import zlib

EXIT_CLEAN, EXIT_PROBLEMS, EXIT_HARNESS = 0, 10, 3


class HarnessError(Exception):
    pass


class WebSocket:
    """Just enough of RFC 6455 for a DevTools client: masked text frames out, frames in."""

    GUID = "258EAFA5-E914-47DA-95CA-C5AB0DC85B11"

    def __init__(self, url, timeout):
        if not url.startswith("ws://"):
            raise HarnessError(f"not a ws:// URL: {url}")
        hostport, _, path = url[len("ws://"):].partition("/")
        host, _, port = hostport.rpartition(":")
        self.sock = socket.create_connection((host, int(port)), timeout=timeout)
        key = base64.b64encode(os.urandom(16)).decode()
        # No Origin header: Chromium only checks --remote-allow-origins when one is sent.
        request = (f"GET /{path} HTTP/1.1\r\nHost: {hostport}\r\nUpgrade: websocket\r\n"
                   f"Connection: Upgrade\r\nSec-WebSocket-Key: {key}\r\n"
                   "Sec-WebSocket-Version: 13\r\n\r\n")
        self.sock.sendall(request.encode())
        self.buffer = b""
        while b"\r\n\r\n" not in self.buffer:
            self._fill()
        head, _, self.buffer = self.buffer.partition(b"\r\n\r\n")
        lines = head.decode("latin-1").split("\r\n")
        if " 101 " not in lines[0] + " ":
            raise HarnessError(f"WebSocket upgrade refused: {lines[0]}")
        headers = {k.strip().lower(): v.strip()
                   for k, _, v in (line.partition(":") for line in lines[1:])}
        accept = base64.b64encode(hashlib.sha1((key + self.GUID).encode()).digest()).decode()
        if headers.get("sec-websocket-accept") != accept:
            raise HarnessError("WebSocket upgrade: wrong Sec-WebSocket-Accept")

    def _fill(self):
        chunk = self.sock.recv(1 << 16)
        if not chunk:
            raise HarnessError("the browser closed the DevTools connection")
        self.buffer += chunk

    def _take(self, n):
        while len(self.buffer) < n:
            self._fill()
        data, self.buffer = self.buffer[:n], self.buffer[n:]
        return data

    def _send_frame(self, opcode, payload):
        header = bytes([0x80 | opcode])
        n = len(payload)
        if n < 126:
            header += bytes([0x80 | n])
        elif n < 1 << 16:
            header += bytes([0x80 | 126]) + struct.pack(">H", n)
        else:
            header += bytes([0x80 | 127]) + struct.pack(">Q", n)
        mask = os.urandom(4)
        masked = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
        self.sock.sendall(header + mask + masked)

    def send_text(self, text):
        self._send_frame(0x1, text.encode())

    def receive_text(self):
        message = b""
        while True:
            b0, b1 = self._take(2)
            opcode, n = b0 & 0x0F, b1 & 0x7F
            if n == 126:
                n = struct.unpack(">H", self._take(2))[0]
            elif n == 127:
                n = struct.unpack(">Q", self._take(8))[0]
            mask = self._take(4) if b1 & 0x80 else None
            payload = self._take(n)
            if mask:
                payload = bytes(b ^ mask[i % 4] for i, b in enumerate(payload))
            if opcode == 0x8:
                raise HarnessError("the browser closed the DevTools WebSocket")
            if opcode == 0x9:
                self._send_frame(0xA, payload)
                continue
            if opcode == 0xA:
                continue
            message += payload
            if b0 & 0x80:  # FIN: the last fragment
                return message.decode()

    def close(self):
        try:
            self._send_frame(0x8, b"")
        except OSError:
            pass
        self.sock.close()


class DevTools:
    """Commands with ids; events are kept in arrival order for the caller."""

    def __init__(self, ws, deadline):
        self.ws, self.deadline, self.next_id, self.events = ws, deadline, 0, []

    def _remaining(self):
        left = self.deadline - time.monotonic()
        if left <= 0:
            raise HarnessError("timed out waiting for the browser")
        return left

    def _receive(self, timeout):
        self.ws.sock.settimeout(timeout)
        return json.loads(self.ws.receive_text())

    def call(self, method, **params):
        self.next_id += 1
        my_id = self.next_id
        self.ws.send_text(json.dumps({"id": my_id, "method": method, "params": params}))
        while True:
            msg = self._receive(self._remaining())
            if msg.get("id") == my_id:
                if "error" in msg:
                    raise HarnessError(f"{method}: {msg['error']}")
                return msg.get("result", {})
            if "method" in msg:
                self.events.append(msg)

    def wait_for(self, method):
        while not any(e["method"] == method for e in self.events):
            msg = self._receive(self._remaining())
            if "method" in msg:
                self.events.append(msg)

    def drain(self, seconds):
        end = time.monotonic() + seconds
        while (left := end - time.monotonic()) > 0:
            try:
                msg = self._receive(left)
            except (socket.timeout, TimeoutError):
                return
            if "method" in msg:
                self.events.append(msg)


def start_browser(chromium, profile, log):
    args = [chromium, "--headless=new", "--no-sandbox", "--disable-gpu",
            "--disable-dev-shm-usage", "--no-first-run", "--no-default-browser-check",
            "--disable-extensions", "--disable-background-networking", "--hide-scrollbars",
            "--window-size=1280,900", "--remote-debugging-port=0",
            f"--user-data-dir={profile}", "about:blank"]
    return subprocess.Popen(args, stdin=subprocess.DEVNULL, stdout=log, stderr=log,
                            start_new_session=True)


def devtools_port(profile, browser, deadline):
    # With --remote-debugging-port=0 Chromium picks a free port and writes it here.
    port_file = pathlib.Path(profile) / "DevToolsActivePort"
    while time.monotonic() < deadline:
        if browser.poll() is not None:
            raise HarnessError(f"the browser exited with code {browser.returncode} at start")
        try:
            lines = port_file.read_text().split("\n")
            if lines[0].strip().isdigit():
                return int(lines[0])
        except FileNotFoundError:
            pass
        time.sleep(0.05)
    raise HarnessError("the browser did not open its DevTools port")


def page_target(port, deadline):
    while True:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list", timeout=10) as r:
                targets = json.load(r)
        except OSError as e:
            if time.monotonic() > deadline:
                raise HarnessError(f"the DevTools HTTP endpoint does not answer: {e}") from e
            targets = []
        pages = [t for t in targets if t.get("type") == "page" and "webSocketDebuggerUrl" in t]
        if pages:
            return pages[0]["webSocketDebuggerUrl"]
        if time.monotonic() > deadline:
            raise HarnessError("the browser has no page target")
        time.sleep(0.1)


IMAGES_JS = """
Promise.all(Array.from(document.images, async (img) => {
  let decoded = true, why = "";
  try { await img.decode(); } catch (e) { decoded = false; why = String(e); }
  return {src: img.getAttribute("src"), url: img.currentSrc, complete: img.complete,
          naturalWidth: img.naturalWidth, naturalHeight: img.naturalHeight, decoded, why};
}))
"""


def png_problem(path):
    """Why the file is not a complete PNG, or None."""
    data = pathlib.Path(path).read_bytes()
    if not data.startswith(b"\x89PNG\r\n\x1a\n"):
        return "no PNG signature"
    pos, header, idat = 8, None, b""
    while True:
        if pos + 12 > len(data):
            return f"truncated at byte {len(data)} (no IEND chunk)"
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        if pos + 12 + n > len(data):
            return f"truncated in the {kind.decode('latin-1')} chunk at byte {pos}"
        body = data[pos + 8:pos + 8 + n]
        if zlib.crc32(kind + body) != struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0]:
            return f"bad CRC in the {kind.decode('latin-1')} chunk at byte {pos}"
        pos += 12 + n
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        elif kind == b"IEND":
            break
    if header is None:
        return "no IHDR chunk"
    width, height, depth, color, _, _, interlace = header
    try:
        inflater = zlib.decompressobj()
        pixels = inflater.decompress(idat)
        if not inflater.eof:
            return "the image data ends early"
    except zlib.error as e:
        return f"the image data does not inflate: {e}"
    channels = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}.get(color)
    if channels and interlace == 0:
        expected = height * (1 + (width * channels * depth + 7) // 8)
        if len(pixels) != expected:
            return f"{len(pixels)} bytes of rows, expected {expected}"
    return None


def problems_in_events(events):
    requests = {}
    problems = []
    for e in events:
        method, p = e["method"], e.get("params", {})
        if method == "Network.requestWillBeSent":
            requests[p["requestId"]] = p["request"]["url"]
        elif method == "Network.loadingFailed":
            url = requests.get(p["requestId"], "?")
            problems.append(f"load failed: {url}: {p.get('errorText', '')}"
                            + (" (canceled)" if p.get("canceled") else ""))
        elif method == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
            text = " ".join(str(a.get("value", a.get("description", ""))) for a in p.get("args", []))
            problems.append(f"console.{p['type']}: {text}")
        elif method == "Runtime.exceptionThrown":
            d = p.get("exceptionDetails", {})
            desc = d.get("exception", {}).get("description") or d.get("text", "")
            problems.append(f"uncaught exception at {d.get('url', '?')}:{d.get('lineNumber', 0) + 1}:"
                            f" {desc.splitlines()[0] if desc else ''}")
        elif method == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
            entry = p["entry"]
            problems.append(f"log error ({entry.get('source')}): {entry.get('text')}"
                            + (f" {entry['url']}" if entry.get("url") else ""))
    return problems


def check(chromium, page, expect_images, screenshot, timeout):
    deadline = time.monotonic() + timeout
    profile = tempfile.mkdtemp(prefix="pf-chromium-")
    log_path = pathlib.Path(profile).with_suffix(".log")
    browser, closed = None, False
    try:
        with open(log_path, "wb") as log:
            browser = start_browser(chromium, profile, log)
            port = devtools_port(profile, browser, deadline)
            ws = WebSocket(page_target(port, deadline), timeout)
            dt = DevTools(ws, deadline)
            for domain in ("Page", "Runtime", "Log", "Network"):
                dt.call(f"{domain}.enable")
            url = pathlib.Path(page).resolve().as_uri()
            nav = dt.call("Page.navigate", url=url)
            problems = []
            if nav.get("errorText"):
                problems.append(f"navigation to {url} failed: {nav['errorText']}")
            else:
                dt.wait_for("Page.loadEventFired")
                dt.drain(0.3)  # late console messages
            images = dt.call("Runtime.evaluate", expression=IMAGES_JS, awaitPromise=True,
                             returnByValue=True)
            if "exceptionDetails" in images:
                raise HarnessError(f"image check script failed: {images['exceptionDetails']}")
            images = images["result"]["value"]
            dt.drain(0.1)
            problems += problems_in_events(dt.events)
            for img in images:
                print(f"image {img['src']}: {img['naturalWidth']}x{img['naturalHeight']}"
                      f"{'' if img['decoded'] else ' (decode failed)'}")
                if not img["complete"] or img["naturalWidth"] <= 0 or not img["decoded"]:
                    problems.append(f"image does not decode: {img['src']}: complete "
                                    f"{img['complete']}, naturalWidth {img['naturalWidth']}"
                                    + (f", {img['why']}" if img["why"] else ""))
                elif img["url"].startswith("file:") and img["url"].lower().endswith(".png"):
                    why = png_problem(urllib.parse.unquote(urllib.parse.urlparse(img["url"]).path))
                    if why:
                        problems.append(f"PNG incomplete or damaged: {img['src']}: {why}")
            print(f"images checked: {len(images)}")
            if expect_images is not None and len(images) != expect_images:
                problems.append(f"{len(images)} images on the page, expected {expect_images}")
            if screenshot:
                size = dt.call("Page.getLayoutMetrics")["cssContentSize"]
                shot = dt.call("Page.captureScreenshot", format="png", captureBeyondViewport=True,
                               clip={"x": 0, "y": 0, "width": size["width"],
                                     "height": size["height"], "scale": 1})
                pathlib.Path(screenshot).parent.mkdir(parents=True, exist_ok=True)
                pathlib.Path(screenshot).write_bytes(base64.b64decode(shot["data"]))
                print(f"screenshot: {pathlib.Path(screenshot).resolve()}")
            try:
                dt.call("Browser.close")
                closed = True
            except (HarnessError, OSError):
                pass
            ws.close()
        return problems
    except (OSError, HarnessError, KeyError, ValueError) as e:
        log_tail = log_path.read_text(errors="replace")[-2000:] if log_path.exists() else ""
        raise HarnessError(f"{e}\nbrowser log (tail):\n{log_tail}") from e
    finally:
        if browser is not None:
            try:
                browser.wait(timeout=5 if closed else 0.1)
            except subprocess.TimeoutExpired:
                os.killpg(browser.pid, 9)  # the browser's own process group only
                browser.wait()
        shutil.rmtree(profile, ignore_errors=True)
        log_path.unlink(missing_ok=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("page")
    ap.add_argument("--chromium", default="chromium")
    ap.add_argument("--expect-images", type=int)
    ap.add_argument("--screenshot")
    ap.add_argument("--timeout", type=float, default=60)
    a = ap.parse_args()
    try:
        problems = check(a.chromium, a.page, a.expect_images, a.screenshot, a.timeout)
    except HarnessError as e:
        print(f"HARNESS ERROR: {e}")
        return EXIT_HARNESS
    for p in problems:
        print(f"PROBLEM: {p}")
    print(f"{a.page}: {'clean' if not problems else f'{len(problems)} problem(s)'}")
    return EXIT_PROBLEMS if problems else EXIT_CLEAN


if __name__ == "__main__":
    sys.exit(main())
