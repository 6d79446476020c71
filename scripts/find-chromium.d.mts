// Types of scripts/find-chromium.mjs, for playwright.config.ts and e2e/ (TypeScript).
export declare const CHROMIUM_ARGS: readonly string[];
export declare function findInstalledChromium(): string | null;
export declare function findChromium(options?: { install?: boolean }): Promise<string>;
export declare function checkWebGL2(executablePath: string): Promise<{ webgl2: boolean; renderer: string | null }>;
