import { defineConfig, type Plugin } from 'vite';

/**
 * The Content-Security-Policy of the built site, as a <meta> tag (static hosts may not set headers):
 * only the site's own scripts, styles, images and fonts; no inline script, no eval, no other origin.
 * - style-src 'self': KaTeX and three.js's CSS2DRenderer set styles through the CSSOM (element.style),
 *   which CSP allows; no style attribute is ever written as markup (katex.render, never renderToString).
 * - font-src 'self': KaTeX's fonts are bundled as files (fonts are never inlined as data: URLs, below).
 * - img-src 'self': the table of contents' thumbnails and the icon.
 * - frame-ancestors, sandbox and report-uri are ignored in a <meta> policy (and logged as errors), so
 *   they are left out; the site may be embedded anywhere, which is the point of embed mode.
 */
export const CONTENT_SECURITY_POLICY = [
  "default-src 'self'",
  "script-src 'self'",
  "style-src 'self'",
  "img-src 'self'",
  "font-src 'self'",
  "connect-src 'self'",
  "worker-src 'self'",
  "manifest-src 'self'",
  "object-src 'none'",
  "base-uri 'self'",
  "form-action 'self'",
].join('; ');

/** Injects the policy at build time only: the dev server injects CSS as <style> elements, which it would block. */
function contentSecurityPolicy(): Plugin {
  return {
    name: 'content-security-policy',
    apply: 'build',
    transformIndexHtml: () => [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY }, injectTo: 'head-prepend' }],
  };
}

// base './' keeps every asset URL relative, so dist/ works from any sub-path of any static host.
export default defineConfig({
  base: './',
  plugins: [contentSecurityPolicy()],
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 800,
    // Small files become data: URLs, which font-src 'self' would refuse (one KaTeX font is under 4 KiB): never fonts.
    assetsInlineLimit: (file) => (/\.(woff2?|ttf)$/.test(file) ? false : undefined),
  },
  preview: { port: 4173, strictPort: true },
  server: { port: 5173 },
});
