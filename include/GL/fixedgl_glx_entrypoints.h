/*
 * The single list of exported GLX entry points (GLX 1.4,
 * GLX_ARB_get_proc_address and the extensions GLX_EXTENSIONS names).
 *
 * Each line is FGL_GLX_ENTRY(return type, name without the "glX" prefix,
 * (parameters)). GL/glx.h generates the prototypes from it, the GLX layer its
 * glXGetProcAddress table. Deliberately without include guards.
 */
/* GLX 1.0 */
FGL_GLX_ENTRY(XVisualInfo *, ChooseVisual, (Display *dpy, int screen, int *attrib_list))
FGL_GLX_ENTRY(GLXContext, CreateContext, (Display *dpy, XVisualInfo *vis, GLXContext share_list, Bool direct))
FGL_GLX_ENTRY(void, DestroyContext, (Display *dpy, GLXContext ctx))
FGL_GLX_ENTRY(Bool, MakeCurrent, (Display *dpy, GLXDrawable drawable, GLXContext ctx))
FGL_GLX_ENTRY(void, CopyContext, (Display *dpy, GLXContext src, GLXContext dst, unsigned long mask))
FGL_GLX_ENTRY(void, SwapBuffers, (Display *dpy, GLXDrawable drawable))
FGL_GLX_ENTRY(GLXPixmap, CreateGLXPixmap, (Display *dpy, XVisualInfo *visual, Pixmap pixmap))
FGL_GLX_ENTRY(void, DestroyGLXPixmap, (Display *dpy, GLXPixmap pixmap))
FGL_GLX_ENTRY(Bool, QueryExtension, (Display *dpy, int *error_base, int *event_base))
FGL_GLX_ENTRY(Bool, QueryVersion, (Display *dpy, int *major, int *minor))
FGL_GLX_ENTRY(Bool, IsDirect, (Display *dpy, GLXContext ctx))
FGL_GLX_ENTRY(int, GetConfig, (Display *dpy, XVisualInfo *visual, int attrib, int *value))
FGL_GLX_ENTRY(GLXContext, GetCurrentContext, (void))
FGL_GLX_ENTRY(GLXDrawable, GetCurrentDrawable, (void))
FGL_GLX_ENTRY(void, WaitGL, (void))
FGL_GLX_ENTRY(void, WaitX, (void))
FGL_GLX_ENTRY(void, UseXFont, (Font font, int first, int count, int list))
/* GLX 1.1 */
FGL_GLX_ENTRY(const char *, QueryExtensionsString, (Display *dpy, int screen))
FGL_GLX_ENTRY(const char *, QueryServerString, (Display *dpy, int screen, int name))
FGL_GLX_ENTRY(const char *, GetClientString, (Display *dpy, int name))
/* GLX 1.2 */
FGL_GLX_ENTRY(Display *, GetCurrentDisplay, (void))
/* GLX 1.3 */
FGL_GLX_ENTRY(GLXFBConfig *, ChooseFBConfig, (Display *dpy, int screen, const int *attrib_list, int *nitems))
FGL_GLX_ENTRY(int, GetFBConfigAttrib, (Display *dpy, GLXFBConfig config, int attribute, int *value))
FGL_GLX_ENTRY(GLXFBConfig *, GetFBConfigs, (Display *dpy, int screen, int *nelements))
FGL_GLX_ENTRY(XVisualInfo *, GetVisualFromFBConfig, (Display *dpy, GLXFBConfig config))
FGL_GLX_ENTRY(GLXWindow, CreateWindow, (Display *dpy, GLXFBConfig config, Window win, const int *attrib_list))
FGL_GLX_ENTRY(void, DestroyWindow, (Display *dpy, GLXWindow window))
FGL_GLX_ENTRY(GLXPixmap, CreatePixmap, (Display *dpy, GLXFBConfig config, Pixmap pixmap, const int *attrib_list))
FGL_GLX_ENTRY(void, DestroyPixmap, (Display *dpy, GLXPixmap pixmap))
FGL_GLX_ENTRY(GLXPbuffer, CreatePbuffer, (Display *dpy, GLXFBConfig config, const int *attrib_list))
FGL_GLX_ENTRY(void, DestroyPbuffer, (Display *dpy, GLXPbuffer pbuf))
FGL_GLX_ENTRY(void, QueryDrawable, (Display *dpy, GLXDrawable draw, int attribute, unsigned int *value))
FGL_GLX_ENTRY(GLXContext, CreateNewContext, (Display *dpy, GLXFBConfig config, int render_type, GLXContext share_list, Bool direct))
FGL_GLX_ENTRY(Bool, MakeContextCurrent, (Display *dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx))
FGL_GLX_ENTRY(GLXDrawable, GetCurrentReadDrawable, (void))
FGL_GLX_ENTRY(int, QueryContext, (Display *dpy, GLXContext ctx, int attribute, int *value))
FGL_GLX_ENTRY(void, SelectEvent, (Display *dpy, GLXDrawable draw, unsigned long event_mask))
FGL_GLX_ENTRY(void, GetSelectedEvent, (Display *dpy, GLXDrawable draw, unsigned long *event_mask))
/* GLX_SGI_make_current_read */
FGL_GLX_ENTRY(Bool, MakeCurrentReadSGI, (Display *dpy, GLXDrawable draw, GLXDrawable read, GLXContext ctx))
FGL_GLX_ENTRY(GLXDrawable, GetCurrentReadDrawableSGI, (void))
/* GLX_MESA_copy_sub_buffer */
FGL_GLX_ENTRY(void, CopySubBufferMESA, (Display *dpy, GLXDrawable drawable, int x, int y, int width, int height))
/* GLX 1.4 and GLX_ARB_get_proc_address */
FGL_GLX_ENTRY(__GLXextFuncPtr, GetProcAddress, (const GLubyte *proc_name))
FGL_GLX_ENTRY(__GLXextFuncPtr, GetProcAddressARB, (const GLubyte *proc_name))
