import { defineConfig } from 'vite';

// base './' keeps every asset URL relative, so dist/ works from any sub-path of any static host.
export default defineConfig({
  base: './',
  build: {
    target: 'es2022',
    chunkSizeWarningLimit: 800,
  },
  preview: { port: 4173, strictPort: true },
  server: { port: 5173 },
});
