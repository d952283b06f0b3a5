/* Preloaded into every test process by the sanitized build (tests/CMakeLists.txt); never part of
 * the application. LeakSanitizer reports at exit, after Qt has closed its X display and Mesa has
 * dlclose'd the GL driver: a leak inside the driver then lies in no mapped module, so the report
 * can neither name it nor be suppressed for it. Keeping every library mapped until the process
 * ends lets lsan.supp name the driver. */
int dlclose(void* handle);

int dlclose(void* handle) {
  (void)handle;
  return 0;
}
