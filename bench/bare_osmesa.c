/* bare_osmesa — the baseline a cglab render process is measured against: create an OSMesa
 * context, draw one lit quad, write the raw pixels. Linked directly against libOSMesa. */
#include <GL/osmesa.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  const int size = 256;
  if (argc != 2) {
    fprintf(stderr, "usage: bare_osmesa OUT.raw\n");
    return 2;
  }
  unsigned char* pixels = malloc((size_t)size * size * 4);
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
  if (!pixels || !ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, size, size)) {
    fprintf(stderr, "bare_osmesa: no context\n");
    return 1;
  }
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glNormal3f(0, 0, 1);
  glBegin(GL_QUADS);
  glVertex2f(-0.5f, -0.5f);
  glVertex2f(0.5f, -0.5f);
  glVertex2f(0.5f, 0.5f);
  glVertex2f(-0.5f, 0.5f);
  glEnd();
  glFinish();
  FILE* f = fopen(argv[1], "wb");
  if (!f || fwrite(pixels, 4, (size_t)size * size, f) != (size_t)size * size || fclose(f) != 0) {
    fprintf(stderr, "bare_osmesa: cannot write %s\n", argv[1]);
    return 1;
  }
  OSMesaDestroyContext(ctx);
  free(pixels);
  return 0;
}
