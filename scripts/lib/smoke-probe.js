// The engine smoke's probe (scripts/engines.ts), evaluated as one expression in the page — the table of contents —
// before a chapter is opened by its hash, in any engine (WebDriver BiDi or classic): it records page errors, and
// reads back each WebGL canvas the app draws, inside the animation frame that drew it (after the frame the drawing
// buffer is cleared), to tell a drawn frame from a blank one. `__smoke.report(id)` says what the chapter shows.
(() => {
  if (window.__smoke) return true;
  const errors = [];
  const contexts = new Map(); // canvas → its WebGL context, as the app got it
  const frames = new WeakMap(); // canvas → the last frame read back
  const describe = (value) => (value && (value.stack || value.message)) || String(value);

  addEventListener('error', (event) => errors.push(`uncaught: ${describe(event.error || event.message)}`));
  addEventListener('unhandledrejection', (event) => errors.push(`unhandled rejection: ${describe(event.reason)}`));
  const consoleError = console.error.bind(console);
  console.error = (...args) => {
    errors.push(`console.error: ${args.map(describe).join(' ')}`);
    consoleError(...args);
  };

  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
    const context = getContext.call(this, type, ...rest);
    if (context && /webgl/.test(type)) contexts.set(this, context);
    return context;
  };

  /** Samples every 7th pixel: how many are not transparent, and how many colours (5 bits a channel) they have. */
  const readBack = (canvas, gl) => {
    const width = gl.drawingBufferWidth;
    const height = gl.drawingBufferHeight;
    if (!width || !height || gl.isContextLost()) return null;
    const pixels = new Uint8Array(width * height * 4);
    gl.readPixels(0, 0, width, height, gl.RGBA, gl.UNSIGNED_BYTE, pixels);
    let samples = 0;
    let opaque = 0;
    const colours = new Set();
    for (let i = 0; i < pixels.length; i += 4 * 7) {
      samples += 1;
      if (pixels[i + 3] === 0) continue;
      opaque += 1;
      colours.add(((pixels[i] >> 3) << 10) | ((pixels[i + 1] >> 3) << 5) | (pixels[i + 2] >> 3));
    }
    return { width, height, samples, opaque, colours: colours.size };
  };
  const drawn = (frame) => frame != null && frame.opaque >= frame.samples * 0.005 && frame.colours >= 4;
  // A frame counts at the canvas's present size: a chapter's first frame may come before its layout sized the canvas.
  const current = (canvas, frame) => frame != null && frame.width === canvas.width && frame.height === canvas.height;

  const requestAnimationFrame = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = (callback) =>
    requestAnimationFrame((time) => {
      callback(time);
      for (const [canvas, gl] of contexts) {
        if (!canvas.isConnected) {
          contexts.delete(canvas);
          continue;
        }
        const last = frames.get(canvas);
        if (drawn(last) && current(canvas, last)) continue; // seen drawn at this size: no more read-backs
        const frame = readBack(canvas, gl);
        if (frame) frames.set(canvas, { ...frame, frames: (last?.frames ?? 0) + 1 });
      }
    });

  /** The visible text of `root` outside KaTeX's MathML copy (read by screen readers, not shown). */
  const shownText = (root) => {
    const parts = [];
    const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const parent = node.parentElement;
      if (!parent || parent.closest('.katex-mathml, script, style, [hidden]')) continue;
      parts.push(node.textContent);
    }
    return parts.join(' ');
  };

  window.__smoke = {
    errors,
    report(id) {
      const root = document.querySelector(`.chapter-${id}[data-state]`);
      if (!root) return { mounted: false, errors: [...errors] };
      let state;
      try {
        state = JSON.parse(root.dataset.state);
      } catch {
        state = null;
      }
      const canvases = [...root.querySelectorAll('canvas')].map((canvas) => {
        const frame = frames.get(canvas);
        return { webgl: contexts.has(canvas), drawn: drawn(frame) && current(canvas, frame), frame: frame ?? null };
      });
      const shapes = 'path, line, circle, ellipse, polyline, polygon, rect';
      const figures = [...root.querySelectorAll('svg')]
        .map((svg) => ({ box: svg.getBoundingClientRect(), shapes: svg.querySelectorAll(shapes).length }))
        .filter(({ box, shapes }) => box.width >= 60 && box.height >= 60 && shapes >= 3)
        .map(({ box, shapes }) => ({ width: Math.round(box.width), height: Math.round(box.height), shapes }));
      const numbers = shownText(root).match(/[−-]?\d+\.\d{4}(?!\d)/g) ?? [];
      return {
        mounted: true,
        state: state !== null && typeof state === 'object',
        views: root.dataset.views ?? '',
        canvases,
        figures,
        numbers: numbers.length,
        sample: numbers.slice(0, 4),
        errors: [...errors],
      };
    },
  };
  return true;
})();
