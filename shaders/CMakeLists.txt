# shaders compiled at build time
