"""A headless Chromium driven over the DevTools protocol on a pipe
(``--remote-debugging-pipe``: JSON messages ending in NUL on file descriptors
3 and 4), with the standard library only: no network, no port."""

from __future__ import annotations

import base64
import json
import os
import shutil
import subprocess
import tempfile
import time
from typing import Any


def chromium_path() -> str | None:
    """The Debian ``chromium`` (or another Chromium on PATH)."""
    for name in ("chromium", "chromium-browser", "google-chrome"):
        if path := shutil.which(name):
            return path
    return None


class Browser:
    """One headless browser with one page attached."""

    def __init__(self, executable: str, width: int = 1400, height: int = 860) -> None:
        self._to_browser_r, self._to_browser_w = os.pipe()
        self._from_browser_r, self._from_browser_w = os.pipe()
        self._profile = tempfile.mkdtemp(prefix="goalmine-chromium-")

        def wire_pipes() -> None:  # in the child: the browser reads fd 3, writes fd 4
            # copies above 4 first: a pipe end may itself be fd 3 or 4
            reads, writes = os.dup(self._to_browser_r), os.dup(self._from_browser_w)
            os.dup2(reads, 3)
            os.dup2(writes, 4)
            os.set_inheritable(3, True)
            os.set_inheritable(4, True)

        self._proc = subprocess.Popen(
            [executable, "--headless", "--disable-gpu", "--no-sandbox", "--remote-debugging-pipe",
             "--no-first-run", "--disable-extensions", "--hide-scrollbars", f"--user-data-dir={self._profile}",
             f"--window-size={width},{height}", "about:blank"],
            stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
            close_fds=False, preexec_fn=wire_pipes)
        os.close(self._to_browser_r)
        os.close(self._from_browser_w)
        self._buffer = b""
        self._next_id = 0
        self._session: str | None = None
        self.size = (width, height)

    def _send(self, method: str, params: dict[str, Any] | None = None, session: bool = True,
              timeout: float = 30.0) -> dict[str, Any]:
        self._next_id += 1
        msg: dict[str, Any] = {"id": self._next_id, "method": method, "params": params or {}}
        if session and self._session:
            msg["sessionId"] = self._session
        os.write(self._to_browser_w, json.dumps(msg).encode() + b"\0")
        deadline = time.monotonic() + timeout
        while True:
            while b"\0" not in self._buffer:
                if time.monotonic() > deadline:
                    raise TimeoutError(f"no answer to {method} in {timeout} s")
                chunk = os.read(self._from_browser_r, 1 << 20)
                if not chunk:
                    raise RuntimeError("chromium closed the DevTools pipe")
                self._buffer += chunk
            raw, self._buffer = self._buffer.split(b"\0", 1)
            reply = json.loads(raw)
            if reply.get("id") == self._next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                result: dict[str, Any] = reply.get("result", {})
                return result

    def open(self, url: str) -> None:
        """Opens ``url`` in a new page and waits for the replay to start."""
        target = self._send("Target.createTarget", {"url": url}, session=False)["targetId"]
        self._session = self._send("Target.attachToTarget", {"targetId": target, "flatten": True},
                                   session=False)["sessionId"]
        self._send("Runtime.enable")
        deadline = time.monotonic() + 30
        while not self.evaluate("typeof window.goalmineView === 'object'"):
            if time.monotonic() > deadline:
                raise TimeoutError(f"the page {url} did not start: {self.evaluate('document.body && document.body.innerText')}")
            time.sleep(0.05)

    def evaluate(self, expression: str) -> Any:
        result = self._send("Runtime.evaluate", {"expression": expression, "returnByValue": True})
        if "exceptionDetails" in result:
            raise RuntimeError(f"{expression}: {result['exceptionDetails']}")
        return result["result"].get("value")

    def state(self) -> dict[str, Any]:
        value: dict[str, Any] = self.evaluate("window.goalmineView.state()")
        return value

    def key(self, key: str, code: str, key_code: int, shift: bool = False) -> None:
        """A real key press (keyDown + keyUp) through the browser's input pipeline."""
        text = key if len(key) == 1 else ""
        base = {"key": key, "code": code, "windowsVirtualKeyCode": key_code, "modifiers": 8 if shift else 0}
        self._send("Input.dispatchKeyEvent", {"type": "keyDown", "text": text, **base})
        self._send("Input.dispatchKeyEvent", {"type": "keyUp", **base})

    def box(self, element_id: str) -> tuple[float, float, float, float]:
        """The element's (left, top, width, height) in the viewport, scrolled into view first."""
        left, top, width, height = self.evaluate(
            f"(() => {{ const e = document.getElementById({element_id!r}); e.scrollIntoView({{block: 'center'}});"
            " const r = e.getBoundingClientRect(); return [r.left, r.top, r.width, r.height]; })()")
        return float(left), float(top), float(width), float(height)

    def hover(self, x: float, y: float) -> None:
        self._send("Input.dispatchMouseEvent", {"type": "mouseMoved", "x": x, "y": y})

    def click(self, x: float, y: float) -> None:
        for kind in ("mousePressed", "mouseReleased"):
            self._send("Input.dispatchMouseEvent", {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1})

    def screenshot(self) -> bytes:
        return base64.b64decode(self._send("Page.captureScreenshot", {"format": "png"})["data"])

    def close(self) -> None:
        try:
            self._send("Browser.close", session=False, timeout=5)
        except (RuntimeError, TimeoutError, OSError):
            pass
        try:
            self._proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self._proc.kill()
            self._proc.wait()
        os.close(self._to_browser_w)
        os.close(self._from_browser_r)
        shutil.rmtree(self._profile, ignore_errors=True)
