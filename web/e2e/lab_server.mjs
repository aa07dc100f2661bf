// A real `aspectlab serve` for the end-to-end tests: a free loopback port, a temporary
// database, the built web app. ASPECTLAB_BINARY names the binary (default build/aspectlab).
// And the browser: Debian's Chromium (CHROMIUM names another), headless, with nothing of its own
// reaching for the network.
import { spawn, spawnSync } from "node:child_process";
import { chromium } from "playwright-core";
import net from "node:net";
import path from "node:path";
import { fileURLToPath } from "node:url";

export const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
const binary = process.env.ASPECTLAB_BINARY ?? path.join(repo, "build", "aspectlab");

// `aspectlab ARGS` run to its end: { status, stdout, stderr }.
export function runLab(args) {
  return spawnSync(binary, args, { encoding: "utf8", env: { ...process.env, ASPECTLAB_DATA: path.join(repo, "data") } });
}

export function freePort() {
  return new Promise((resolve, reject) => {
    const s = net.createServer();
    s.once("error", reject);
    s.listen(0, "127.0.0.1", () => {
      const { port } = s.address();
      s.close(() => resolve(port));
    });
  });
}

// Resolves with the child process once it prints that it serves.
export async function startServer(port, dir) {
  const child = spawn(
    binary,
    ["serve", "--port", String(port), "--db", path.join(dir, "e2e.db"), "--web", path.join(repo, "web", "dist"),
     "--data", path.join(repo, "data")],
    { stdio: ["ignore", "pipe", "pipe"] },
  );
  let output = "";
  await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error(`server did not start in 20 s:\n${output}`)), 20000);
    const onData = (d) => {
      output += d;
      if (output.includes("aspectlab serving on")) {
        clearTimeout(timer);
        resolve();
      }
    };
    child.stdout.on("data", onData);
    child.stderr.on("data", onData);
    child.once("exit", (code) => reject(new Error(`server exited with ${code}:\n${output}`)));
  });
  return child;
}

export const e2eOut = process.env.ASPECTLAB_E2E_OUT ?? path.join(repo, "build", "e2e");

export function launchBrowser() {
  return chromium.launch({
    executablePath: process.env.CHROMIUM ?? "/usr/bin/chromium",
    headless: true,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--disable-dev-shm-usage"],
  });
}
