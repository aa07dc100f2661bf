// The sim world in 3D (three.js): the table, the robot's links and the object with its tags,
// from /scene live or at the stored step on show, with the camera's frustum where the scene
// sends it. Drag to orbit, wheel to zoom.
import { html, render } from "lit-html";
import * as THREE from "three";
import { OrbitControls } from "three/examples/jsm/controls/OrbitControls.js";

import { sceneBounds, sceneShapes, type Shape } from "../scene_shapes";
import type { Panel } from "./panel";
import type { Lab, LabState } from "../lab";

export function scenePanel(root: HTMLElement, _lab: Lab): Panel {
  let view: SceneView | null = null;
  let failure = "";
  let updates = 0;
  let last: unknown = null;
  return {
    update(s: LabState) {
      const shown = s.scene;
      render(
        html`<figure id="scene-panel" class="scene3d" ?hidden=${!shown}>
          <figcaption>The sim world in 3D: drag to turn, wheel to zoom</figcaption>
          <div id="scene-view" class="scene-view"></div>
          <p id="scene-info" class="camera-info"></p>
        </figure>`,
        root,
      );
      if (!shown || shown === last) return;
      last = shown;
      const info = root.querySelector<HTMLElement>("#scene-info")!;
      if (!view && !failure) {
        try {
          view = new SceneView(root.querySelector<HTMLElement>("#scene-view")!);
        } catch (e) {
          failure = `no WebGL here: ${e instanceof Error ? e.message : String(e)}`;
        }
      }
      if (!view) {
        info.textContent = failure;
        return;
      }
      const shapes = sceneShapes(shown);
      view.show(shapes);
      updates++;
      const el = root.querySelector<HTMLElement>("#scene-view")!;
      el.dataset.updates = String(updates);
      el.dataset.shapes = String(shapes.length);
      el.dataset.entities = [...new Set(shapes.map((x) => x.entity))].join(" ");
      info.textContent = `${new Set(shapes.map((x) => x.entity)).size} bodies, ${shapes.length} shapes`;
    },
  };
}

class SceneView {
  private renderer: THREE.WebGLRenderer;
  private scene = new THREE.Scene();
  private camera: THREE.PerspectiveCamera;
  private controls: OrbitControls;
  private objects = new Map<string, THREE.Object3D>();
  private framed = false;

  constructor(el: HTMLElement) {
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio);
    const w = Math.max(320, el.clientWidth), h = Math.round(w * 0.6);
    this.renderer.setSize(w, h);
    el.appendChild(this.renderer.domElement);
    this.scene.background = new THREE.Color(0xf4f6f8);
    this.camera = new THREE.PerspectiveCamera(45, w / h, 0.01, 20);
    this.camera.up.set(0, 0, 1); // the world's z is up
    this.scene.add(new THREE.AmbientLight(0xffffff, 0.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(0.6, -1.2, 2);
    this.scene.add(sun);
    this.scene.add(new THREE.AxesHelper(0.15));
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener("change", () => this.draw());
    new ResizeObserver(() => {
      const width = Math.max(320, el.clientWidth), height = Math.round(width * 0.6);
      this.renderer.setSize(width, height);
      this.camera.aspect = width / height;
      this.camera.updateProjectionMatrix();
      this.draw();
    }).observe(el);
  }

  show(shapes: Shape[]): void {
    const seen = new Set<string>();
    for (const s of shapes) {
      seen.add(s.key);
      let o = this.objects.get(s.key);
      if (!o) {
        o = build(s);
        this.objects.set(s.key, o);
        this.scene.add(o);
      }
      o.position.set(...s.position);
      o.quaternion.set(...s.quaternion);
    }
    for (const [key, o] of this.objects)
      if (!seen.has(key)) {
        this.scene.remove(o);
        this.objects.delete(key);
      }
    if (!this.framed) this.frame(shapes);
    this.draw();
  }

  // From behind the robot's right shoulder, looking at the object and the robot (the table and
  // the frustum left out of the framing: they would make the object small).
  private frame(shapes: Shape[]): void {
    const b = sceneBounds(shapes.filter((s) => s.entity !== "table" && s.entity !== "camera"));
    if (!b) return;
    const c = new THREE.Vector3((b.min[0] + b.max[0]) / 2, (b.min[1] + b.max[1]) / 2, (b.min[2] + b.max[2]) / 2);
    const span = Math.max(b.max[0] - b.min[0], b.max[1] - b.min[1], 0.4);
    this.camera.position.set(c.x + 0.8 * span, c.y - 1.2 * span, c.z + 0.9 * span);
    this.controls.target.copy(c);
    this.controls.update();
    this.framed = true;
  }

  private draw(): void {
    this.renderer.render(this.scene, this.camera);
  }
}

function build(s: Shape): THREE.Object3D {
  const color = new THREE.Color(s.color[0], s.color[1], s.color[2]);
  if (s.kind === "lines") {
    const g = new THREE.BufferGeometry().setFromPoints((s.points ?? []).map((p) => new THREE.Vector3(...p)));
    return new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color }));
  }
  const material = new THREE.MeshStandardMaterial({ color, roughness: 0.8, transparent: s.color[3] < 1, opacity: s.color[3] });
  if (s.kind === "cube") return new THREE.Mesh(new THREE.BoxGeometry(...s.size), material);
  // A foxglove cylinder's axis is its local z; three's is y.
  const g = new THREE.CylinderGeometry(s.size[0] / 2, s.size[0] / 2, s.size[2], 24);
  g.rotateX(Math.PI / 2);
  return new THREE.Mesh(g, material);
}
