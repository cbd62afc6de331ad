/**
 * The smallest W3C WebDriver client the engine smoke needs: a session, navigation, the window size, scripts and a
 * screenshot, each one HTTP call (fetch) to a driver such as WebKitGTK's WebKitWebDriver.
 */
import { spawn, type ChildProcess } from 'node:child_process';
import { sleep } from './site';

interface Reply {
  value: unknown;
}

export class WebDriverSession {
  private constructor(
    private readonly base: string,
    readonly id: string,
    readonly capabilities: Record<string, unknown>,
  ) {}

  static async create(base: string, capabilities: Record<string, unknown>): Promise<WebDriverSession> {
    const value = (await call(base, 'POST', '/session', { capabilities: { alwaysMatch: capabilities } })) as {
      sessionId: string;
      capabilities: Record<string, unknown>;
    };
    return new WebDriverSession(base, value.sessionId, value.capabilities);
  }

  private call(method: string, path: string, body?: unknown): Promise<unknown> {
    return call(this.base, method, `/session/${this.id}${path}`, body);
  }

  async navigate(url: string): Promise<void> {
    await this.call('POST', '/url', { url });
  }

  async setWindowSize(width: number, height: number): Promise<void> {
    await this.call('POST', '/window/rect', { width, height });
  }

  /** Runs `body` (a function body: `return …`) in the page and returns its JSON value. */
  async execute<T>(body: string, args: readonly unknown[] = []): Promise<T> {
    return (await this.call('POST', '/execute/sync', { script: body, args })) as T;
  }

  /** Runs `expression` (a value or a promise) in the page and returns what it resolves to. */
  async evaluate<T>(expression: string): Promise<T> {
    const body = `const done = arguments[arguments.length - 1];
      Promise.resolve().then(() => (${expression})).then(
        (value) => done({ ok: true, value }),
        (error) => done({ ok: false, error: String(error && error.stack || error) }),
      );`;
    const result = (await this.call('POST', '/execute/async', { script: body, args: [] })) as
      { ok: true; value: T } | { ok: false; error: string };
    if (!result.ok) throw new Error(`in the page: ${result.error}`);
    return result.value;
  }

  /** The window's screenshot as PNG bytes. */
  async screenshot(): Promise<Buffer> {
    return Buffer.from((await this.call('GET', '/screenshot')) as string, 'base64');
  }

  async delete(): Promise<void> {
    await this.call('DELETE', '');
  }
}

async function call(base: string, method: string, path: string, body?: unknown): Promise<unknown> {
  const response = await fetch(`${base}${path}`, {
    method,
    headers: { 'content-type': 'application/json; charset=utf-8' },
    body: body === undefined ? undefined : JSON.stringify(body),
  });
  const reply = (await response.json()) as Reply;
  if (!response.ok) {
    const error = reply.value as { error?: string; message?: string };
    throw new Error(`WebDriver ${method} ${path}: ${error.error ?? response.status}: ${error.message ?? ''}`);
  }
  return reply.value;
}

export interface Driver {
  readonly url: string;
  stop(): Promise<void>;
}

/** Starts a WebDriver server (`command --port=<port>`) and waits until it answers /status. */
export async function startDriver(command: string, port: number): Promise<Driver> {
  const child: ChildProcess = spawn(command, [`--port=${port}`], { stdio: ['ignore', 'ignore', 'inherit'] });
  let exited: number | null = null;
  child.on('exit', (code) => (exited = code ?? -1));
  const url = `http://127.0.0.1:${port}`;
  const stop = async () => {
    if (exited !== null) return;
    child.kill('SIGTERM');
    await new Promise((resolve) => child.once('exit', resolve));
  };
  const deadline = Date.now() + 20_000;
  for (;;) {
    if (exited !== null) throw new Error(`${command} exited with ${String(exited)} (is port ${port} taken?)`);
    try {
      if ((await fetch(`${url}/status`)).ok) return { url, stop };
    } catch {
      // not up yet
    }
    if (Date.now() > deadline) {
      await stop();
      throw new Error(`${command} did not answer within 20 s`);
    }
    await sleep(100);
  }
}
