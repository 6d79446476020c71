import type { Material, Object3D, Texture } from 'three';

/**
 * Disposes every geometry, material and texture under root. Scenes call it in
 * dispose() so renderer.info.memory returns to zero.
 */
export function disposeObject(root: Object3D): void {
  root.traverse((o) => {
    const mesh = o as Object3D & { geometry?: { dispose(): void }; material?: Material | Material[] };
    mesh.geometry?.dispose();
    const mats = Array.isArray(mesh.material) ? mesh.material : mesh.material ? [mesh.material] : [];
    for (const m of mats) disposeMaterial(m);
    // Instanced meshes hold their own per-instance buffers.
    if ((o as Object3D & { isInstancedMesh?: boolean }).isInstancedMesh) (o as unknown as { dispose(): void }).dispose();
  });
}

function disposeMaterial(m: Material): void {
  for (const value of Object.values(m)) {
    if (value && typeof value === 'object' && (value as Texture).isTexture) (value as Texture).dispose();
  }
  m.dispose();
}
