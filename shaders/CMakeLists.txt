# The renderer's GLSL, embedded into diaphane_render as Qt resources under :/shaders.
# Programs are in this folder; the snippets they #include (one CPU twin each in core/reference)
# are in snippets/.
set(DIAPHANE_SHADER_FILES
  mesh.vert depth.frag fragments.frag fullscreen.vert resolve.comp heatmap.frag anaglyph.frag
  snippets/compositing.glsl snippets/ray.glsl snippets/roi.glsl snippets/shading.glsl
  snippets/heat.glsl snippets/classification.glsl snippets/nodes.glsl snippets/fraglist.glsl
  snippets/emptyspace.glsl snippets/preintegration.glsl
  PARENT_SCOPE)
