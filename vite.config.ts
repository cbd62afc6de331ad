import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';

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
    transformIndexHtml: () => [
      {
        tag: 'meta',
        attrs: { 'http-equiv': 'Content-Security-Policy', content: CONTENT_SECURITY_POLICY },
        injectTo: 'head-prepend',
      },
    ],
  };
}

// base './' keeps every asset URL relative, so dist/ works from any sub-path of any static host.
export default defineConfig({
  base: './',
  plugins: [
    contentSecurityPolicy(),
    // Offline after the first visit: a Workbox service worker precaches the whole site (every chapter's chunk,
    // the styles, KaTeX's woff2 fonts, the thumbnails). A new deploy waits until the page offers a Reload (src/app/offline.ts).
    VitePWA({
      registerType: 'prompt',
      injectRegister: null,
      // The icons are in public/ and globPatterns takes them already.
      includeManifestIcons: false,
      manifest: {
        name: 'Quaternion Lab',
        short_name: 'Quaternion Lab',
        description:
          'Interactive lessons on 3D rotation: Euler transforms, quaternions, slerp, rotation matrices and gimbal lock.',
        start_url: './',
        scope: './',
        display: 'standalone',
        background_color: '#f7f7f4',
        theme_color: '#2457c5',
        icons: [
          { src: 'icon-192.png', sizes: '192x192', type: 'image/png' },
          { src: 'icon-512.png', sizes: '512x512', type: 'image/png' },
          { src: 'favicon.svg', sizes: 'any', type: 'image/svg+xml' },
        ],
      },
      workbox: {
        // Browsers that run this app all take woff2, so the other KaTeX font formats stay out of the cache.
        globPatterns: ['**/*.{js,css,html,svg,png,woff2,webmanifest}'],
        navigateFallback: 'index.html',
        cleanupOutdatedCaches: true,
      },
    }),
  ],
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 800,
    // Small files become data: URLs, which font-src 'self' would refuse (one KaTeX font is under 4 KiB): never fonts.
    assetsInlineLimit: (file) => (/\.(woff2?|ttf)$/.test(file) ? false : undefined),
  },
  preview: { port: 4173, strictPort: true },
  server: { port: 5173 },
});
