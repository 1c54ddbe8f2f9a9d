/**
 * The printed result: Markdown tables (so they can go into the README as printed) and one
 * PASS/MISS line per budget.
 */

export const kB = (bytes: number): string => (bytes / 1000).toFixed(1);
export const ms = (value: number): string => (Number.isFinite(value) ? value.toFixed(0) : "–");
export const ms1 = (value: number): string => (Number.isFinite(value) ? value.toFixed(1) : "–");
export const ratio = (value: number): string => `${value.toFixed(2)}×`;

export function median(values: number[]): number {
  const sorted = [...values].sort((a, b) => a - b);
  if (sorted.length === 0) return Number.NaN;
  const middle = Math.floor(sorted.length / 2);
  return sorted.length % 2 === 1 ? sorted[middle] : (sorted[middle - 1] + sorted[middle]) / 2;
}

export function table(title: string, header: string[], rows: string[][]): string {
  const widths = header.map((cell, column) =>
    Math.max(cell.length, ...rows.map((row) => row[column].length)),
  );
  const line = (cells: string[]): string =>
    `| ${cells.map((cell, column) => cell.padEnd(widths[column])).join(" | ")} |`;
  return [
    `### ${title}`,
    "",
    line(header),
    `| ${widths.map((width) => "-".repeat(width)).join(" | ")} |`,
    ...rows.map(line),
    "",
  ].join("\n");
}

export interface Budget {
  name: string;
  measured: string;
  pass: boolean;
}

export function budgets(lines: Budget[]): string {
  return [
    "### Budgets",
    "",
    ...lines.map((budget) => `- ${budget.pass ? "PASS" : "MISS"}  ${budget.name}: ${budget.measured}`),
    "",
  ].join("\n");
}
