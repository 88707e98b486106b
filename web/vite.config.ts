import { defineConfig } from "vite";

// `npm run dev` proxies the API to a running mission service (VANTAGE_HTTP=127.0.0.1:PORT); `npm run build`
// writes web/dist, which vantage-mission serves.
export default defineConfig({
  server: {
    proxy: { "/v1": `http://${process.env.VANTAGE_HTTP ?? "127.0.0.1:8060"}` },
  },
  build: { outDir: "dist", emptyOutDir: true, chunkSizeWarningLimit: 1000 },
});
