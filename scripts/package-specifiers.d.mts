export function packageSpecifiers(source: string): string[];
