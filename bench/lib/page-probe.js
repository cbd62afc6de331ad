// The page benchmarks' probe (bench/pages.bench.ts), installed as an init script before any of a page's own code —
// the app's or the bare teapot page's alike — as plain JavaScript (tsx would wrap a serialized function's names).
// It measures, without touching the page's code:
// - animation frames requested and run (idle);
// - each frame that draws WebGL: the time of its requestAnimationFrame callbacks, then of the GPU finishing their
//   draw calls (a 1-pixel readPixels waits for it) and of the style and layout they left (read back at once);
// - the end of the first frame drawn, and of the first drawn at the canvas's full size (a chapter may draw once
//   before its layout has sized the canvas), in ms since the navigation started; and when a chapter mounted.
(() => {
  const probe = {
    requests: 0,
    callbacks: 0,
    firstDraw: null,
    firstFull: null,
    drawnFrames: 0,
    mounted: null,
    waiters: [],
  };
  window.__bench = probe;

  // When a chapter first publishes its state (the runtime mounts it): a 2D chapter's first frame follows.
  new MutationObserver((_records, observer) => {
    if (document.querySelector('.chapter[data-state]')) {
      probe.mounted = performance.now();
      observer.disconnect();
    }
  }).observe(document, { subtree: true, childList: true, attributes: true, attributeFilter: ['data-state'] });

  let drewWith = null; // the context that drew during the current callback
  const drawCalls = ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements'];
  for (const proto of [WebGLRenderingContext.prototype, WebGL2RenderingContext.prototype]) {
    for (const name of drawCalls) {
      const original = proto[name];
      if (!original) continue;
      proto[name] = function (...args) {
        drewWith = this; // eslint-disable-line @typescript-eslint/no-this-alias -- the context that drew
        return original.apply(this, args);
      };
    }
  }
  const pixel = new Uint8Array(4);

  let frameTime = null;
  let frameCost = 0;
  const requestAnimationFrame = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback) => {
    probe.requests += 1;
    return requestAnimationFrame((time) => {
      probe.callbacks += 1;
      if (time !== frameTime) {
        frameTime = time;
        frameCost = 0;
      }
      const start = performance.now();
      drewWith = null;
      try {
        callback(time);
      } finally {
        const gl = drewWith;
        drewWith = null;
        if (gl && !gl.isContextLost()) {
          gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel); // waits for the GPU (here, software GL)
          void document.documentElement.getBoundingClientRect(); // style and layout the frame left
          const end = performance.now();
          frameCost += end - start;
          probe.drawnFrames += 1;
          if (probe.firstDraw === null) probe.firstDraw = end;
          const canvas = gl.canvas;
          const ratio = Math.min(window.devicePixelRatio || 1, 2);
          const full =
            canvas.clientWidth > 0 &&
            Math.abs(gl.drawingBufferWidth - Math.round(canvas.clientWidth * ratio)) <= 1 &&
            Math.abs(gl.drawingBufferHeight - Math.round(canvas.clientHeight * ratio)) <= 1;
          if (full && probe.firstFull === null) probe.firstFull = end;
          for (const resolve of probe.waiters.splice(0)) resolve(frameCost);
        } else {
          frameCost += performance.now() - start;
        }
      }
    });
  };

  /** The cost (ms) of the next frame that draws, or null when none is drawn within `timeoutMs`. */
  probe.nextDrawn = (timeoutMs) =>
    new Promise((resolve) => {
      probe.waiters.push(resolve);
      setTimeout(() => {
        const index = probe.waiters.indexOf(resolve);
        if (index >= 0) {
          probe.waiters.splice(index, 1);
          resolve(null);
        }
      }, timeoutMs);
    });
  /** Animation frames requested and run over `ms`, untouched (a timer, nothing else, runs meanwhile). */
  probe.idle = (ms) =>
    new Promise((resolve) => {
      const before = { requests: probe.requests, callbacks: probe.callbacks };
      setTimeout(
        () => resolve({ requests: probe.requests - before.requests, callbacks: probe.callbacks - before.callbacks }),
        ms,
      );
    });
})();
