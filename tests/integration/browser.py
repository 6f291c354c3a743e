"""Shared Playwright helpers: Debian's Chromium, headless with software WebGL, no download.

viser draws with three.js, so the browser needs WebGL: ANGLE on SwiftShader gives WebGL 2
without a GPU. Screenshots are decoded to numpy so a test can count the pixels of a colour
that only one scene element uses, which fails loudly when nothing rendered.
"""

from __future__ import annotations

import asyncio
import contextlib
import math
from collections.abc import AsyncIterator, Awaitable, Callable
from dataclasses import dataclass
from pathlib import Path

import imageio.v3 as iio
import numpy as np
from playwright.async_api import Browser, Page, async_playwright
from playwright.async_api import TimeoutError as PlaywrightTimeout

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = (
    "--headless=new",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
)
ARTIFACTS = Path(__file__).resolve().parents[1] / "artifacts"
VIEWPORT = {"width": 1024, "height": 768}

Rgb = tuple[int, int, int]


@contextlib.asynccontextmanager
async def chromium() -> AsyncIterator[Browser]:
    async with async_playwright() as p:
        browser = await p.chromium.launch(executable_path=CHROMIUM, args=list(CHROMIUM_ARGS))
        try:
            yield browser
        finally:
            await browser.close()


@contextlib.asynccontextmanager
async def page_at(url: str, console: list[str] | None = None) -> AsyncIterator[Page]:
    """A fresh browser with one page opened at ``url``; console lines go to ``console``."""
    async with chromium() as browser:
        page = await browser.new_page(viewport=VIEWPORT)
        if console is not None:
            page.on("console", lambda msg: console.append(f"{msg.type}: {msg.text}"))
        await page.goto(url)
        yield page


@contextlib.asynccontextmanager
async def viser_page(
    url: str, ready_text: str, console: list[str] | None = None, timeout_s: float = 60.0
) -> AsyncIterator[Page]:
    """Like :func:`page_at`, entered once the GUI shows ``ready_text`` (so the websocket is
    up and the server's state replayed) and the 3D canvas exists."""
    async with page_at(url, console) as page:
        await page.get_by_text(ready_text, exact=True).first.wait_for(timeout=timeout_s * 1000)
        await page.locator("canvas").first.wait_for(timeout=timeout_s * 1000)
        await dismiss_software_webgl_notice(page)
        yield page


async def dismiss_software_webgl_notice(page: Page) -> None:
    """viser warns about SwiftShader in a toast over the scene; close it if it shows."""
    close = page.locator(".mantine-Notification-closeButton").first
    with contextlib.suppress(PlaywrightTimeout):  # absent on a real GPU: nothing to dismiss
        await close.wait_for(timeout=5000)
        await close.click(timeout=5000)
        await close.wait_for(state="detached", timeout=5000)


async def screenshot_rgb(page: Page, name: str | None = None) -> np.ndarray:
    """The page as an (H, W, 3) uint8 array; also saved to tests/artifacts/<name> if named."""
    png = await page.screenshot()
    if name is not None:
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        (ARTIFACTS / name).write_bytes(png)
    return np.asarray(iio.imread(png))[..., :3]


def count_near(img: np.ndarray, rgb: Rgb, tol: int = 40) -> int:
    """Pixels within ``tol`` (per channel) of ``rgb``."""
    diff = np.abs(img.astype(np.int16) - np.asarray(rgb, dtype=np.int16))
    return int(np.count_nonzero((diff <= tol).all(axis=-1)))


def count_matching(img: np.ndarray, mask_fn: Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]) -> int:
    """Pixels for which ``mask_fn(r, g, b)`` is true (for shaded colours, e.g. 'blue wins')."""
    r, g, b = (img[..., i].astype(np.int16) for i in range(3))
    return int(np.count_nonzero(mask_fn(r, g, b)))


async def wait_for_screenshot(
    page: Page, accept: Callable[[np.ndarray], bool], timeout_s: float = 60.0,
    page_shows: Callable[[], Awaitable[bool]] | None = None,
) -> np.ndarray:
    """Screenshot until ``accept`` says the frame shows what we wait for (or time out), and
    ``page_shows`` holds for the page right after that frame: the two are seen together (a
    scene and a GUI readout checked apart can come from two different moments of a flight)."""

    async def poll() -> np.ndarray:
        while True:
            img = await screenshot_rgb(page)
            if accept(img) and (page_shows is None or await page_shows()):
                return img
            await page.wait_for_timeout(100)  # let the renderer draw another frame

    return await asyncio.wait_for(poll(), timeout_s)


# --- aiming the real mouse at scene points (the viewer's opening camera, Z up) -----------

Vec3 = tuple[float, float, float]


@dataclass(frozen=True, slots=True)
class ScreenCamera:
    """A pinhole camera as three.js draws it: vertical field of view, world Z up."""

    position_m: Vec3
    look_at_m: Vec3
    fov_rad: float
    size_px: tuple[int, int] = (VIEWPORT["width"], VIEWPORT["height"])

    def _axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        forward = np.subtract(self.look_at_m, self.position_m)
        forward /= np.linalg.norm(forward)
        right = np.cross(forward, (0.0, 0.0, 1.0))
        right /= np.linalg.norm(right)
        return forward, right, np.cross(right, forward)

    def _focal_px(self) -> float:
        return self.size_px[1] / 2 / math.tan(self.fov_rad / 2)

    def project(self, point_m: Vec3) -> tuple[float, float]:
        """Page pixel (x right, y down) where ``point_m`` is drawn."""
        forward, right, up = self._axes()
        d = np.subtract(point_m, self.position_m)
        depth, f = float(d @ forward), self._focal_px()
        return (self.size_px[0] / 2 + f * float(d @ right) / depth, self.size_px[1] / 2 - f * float(d @ up) / depth)

    def on_height(self, pixel: tuple[float, float], z_m: float) -> Vec3:
        """The world point at height ``z_m`` that is drawn at ``pixel`` (a drag in that plane)."""
        forward, right, up = self._axes()
        f = self._focal_px()
        ray = forward + right * (pixel[0] - self.size_px[0] / 2) / f - up * (pixel[1] - self.size_px[1] / 2) / f
        t = (z_m - self.position_m[2]) / ray[2]
        x, y, z = np.add(self.position_m, t * ray)
        return (float(x), float(y), float(z))


async def mouse_drag(page: Page, start_px: tuple[float, float], end_px: tuple[float, float], steps: int = 12) -> None:
    """Press at ``start_px``, move to ``end_px`` through ``steps`` pointer events, release."""
    await page.mouse.move(*start_px)
    await page.mouse.down()
    await page.mouse.move(*end_px, steps=steps)
    await page.mouse.up()
