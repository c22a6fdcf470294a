/* xtreeview.c */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/keysym.h>

#ifdef __USE_BSD
#define __USE_BSD
#endif
#include <math.h>

#include "trim/trim.h"
#include "trim/test/xtview_a.h"

static Trimmed_nurbs_t *tnurbs;      /* trimmed nurbs surface */
static Trimmed_surface_t *vtsurf[1]; /* tessellation data */

static int visid;
static Display *disp;
static TWin_t win;
static GC gc;
static Colormap map;
static unsigned long color[2];

int main( int argc, char **argv )
{
    FILE *f;
    REAL diag, ccr, stima_srt, stima_crt;
    Trim_par_t par;
    Bbox_t bb;

    if ( argc!=2 ) {
        printf( "Usage: xtview treefile \n" );
        printf( " treefile trimmed NURBS surface (.tree)\n\n" );
        exit( 1 );
    }
    if ( (f=fopen(argv[1], "r" ))==NULL ) {
        fprintf( stderr, "xtview: Cannot open %s\n", argv[1] );
        exit( 1 );
    }

    if( Trim_read_trimmed_nurbs(f, &tnurbs) ) {
        fprintf( stderr, "xtview: Bad file format %s\n", argv[1] );
        exit( 1 );
    }
    fclose( f );

    Trim_nurbs_bbox( tnurbs->nurbs, &bb );

    /* surface SRT estimate */
    ccr = 0.5*sqrt(SQR(bb.xmax-bb.xmin)+SQR(bb.ymax-bb.ymin)+
            SQR(bb.zmax-bb.zmin));
    stima_srt = ccr/200.0;
    /* trimming curves CRT estimate */
    diag = sqrt(SQR(bb.xmax-bb.xmin)+SQR(bb.ymax-bb.ymin)+
            SQR(bb.zmax-bb.zmin));
    stima_crt = diag/30.0;

    Trim_set_params( _TRIM_ADAPTIVE, 0, 0, stima_srt, stima_crt, &par );
    if( Trim_triangulation( tnurbs, &par, &vtsurf[0] ) ) {
        printf( "xtview: %s\n", Trim_error_msg() );
        exit( 1 );
    }
    Trim_new_surface( tnurbs->nurbs, vtsurf[0] );

    init_X( &disp, &map );
    Trim_init( disp, map );

    win.xpos = XW, win.ypos = YW;
    win.vxmin = 0, win.vymin = 0;
    win.width = WW, win.height = HW;
    win.flag = _TRIM_DEFPIX;
    new_window( disp, &win, &gc, map );

    visual_do( disp, &win, gc, vtsurf );

    Trim_delete_surface( vtsurf[0] );

    Trim_close();
    XFreePixmap( disp, win.pixid );
    XDestroyWindow( disp, win.winid );
    XFreeGC( disp, gc );
    XCloseDisplay( disp );
    return 0;
}

/*----- local functions -----*/

static
void init_X( Display **disp, Colormap *map )
{
    if ( (*disp=XOpenDisplay(""))==NULL ) {
        fprintf( stderr, "xtview: Cannot open display\n" );
        exit( 1 );
    }
    *map = DefaultColormap( *disp, DefaultScreen(*disp) );
    color[0] = _trim_grey[0];
    color[1] = _trim_grey[_TRIM_NGREY-1];
}

static
void new_window( Display *disp, TWin_t *win, GC *gc, Colormap cmap )
{
    Window root;
    XSizeHints win_h;
    XSetWindowAttributes att;

    root = DefaultRootWindow( disp );
    *gc = XCreateGC( disp, root, 0, 0 );

    win_h.x = win->xpos;
    win_h.y = win->ypos;
    win_h.width = win->vxmin+win->width-1;
    win_h.height = win->vymin+win->height-1;
    win_h.flags = USPosition | PSize;
    att.backing_store=Always;
    win->pixid = _TRIM_NO_ID;
    win->winid = XCreateSimpleWindow( disp, root, win_h.x, win_h.y,
            (unsigned int)win_h.width, (unsigned int)win_h.height, 10,
            color[1], color[0] );
    XChangeWindowAttributes( disp, win->winid, CWBackingStore, &att );
    XSetStandardProperties( disp, win->winid, "xtview", NULL, None,
            0, 0, &win_h );
    XSetWindowColormap( disp, win->winid, cmap );
    win->pixid = XCreatePixmap( disp, win->winid,
            (unsigned int)win_h.width, (unsigned int)win_h.height,
            (unsigned int)DefaultDepth( disp, DefaultScreen( disp ) ) );
    win->id = (win->flag==_TRIM_DEFWIN) ? win->winid : win->pixid;
    XSelectInput( disp, win->winid, KeyPressMask );
    XMapRaised( disp, win->winid );
    XFlush( disp );
}

static
BOOL new_cop( point_r3 *cop, point_r3 *cs, int dir )
{
    point_r3 copt;
    REAL ro,teta,fi;

    copt.x = cop->x - cs->x;
    copt.y = cop->y - cs->y;
    copt.z = cop->z - cs->z;

    ro = sqrt(SQR(copt.x)+SQR(copt.y)+SQR(copt.z));
    teta = atan2(copt.y,copt.x);
    fi = acos(copt.z/ro);

    switch(dir) {
    case 1:
        fi -= M_PI/ROTSTEP;
        if (fi<0.1) return FALSE;
        break;
    case 2:
        if (teta>2*M_PI) teta -= 2*M_PI;
        teta += M_PI/ROTSTEP;
        break;
    case 3:
        fi += M_PI/ROTSTEP;
        if (fi>3.1) return FALSE;
        break;
    case 4:
        if (teta<0) teta += 2*M_PI;
        teta -= M_PI/ROTSTEP;
        break;
    }
    cop->x = cs->x+(REAL)(ro*sin(fi)*cos(teta));
    cop->y = cs->y+(REAL)(ro*sin(fi)*sin(teta));
    cop->z = cs->z+(REAL)(ro*cos(fi));
    return TRUE;
}

static
void visual_do( Display *disp, TWin_t *win, GC gc, Trimmed_surface_t **data )
{
    XEvent xevent;
    Obj_attrib_t attr;
    Visual_par_t vis;
    View_par_t view;
    BOOL quit=FALSE;
    Bbox_t bb;
    REAL cr;
    point_r3 cop_o;
    BOOL cop_flag=TRUE;

    printf( "\nKeys: LEFT, RIGHT, UP, DOWN -rotate object\n" );
    printf( "      KP4, KP6, KP8, KP2  -object point\n" );
    printf( "      KP+                      -zoom in\n");
    printf( "      KP-                      -zoom out\n");
    printf( "      w (Wire Frame)  d (depth cueing)\n");
    printf( "      h (Hidden Line)  f (Flat Shading)\n");
    printf( "      g (Gouraud Shading) p (Phong Shading) \n");
    printf( "      ESC                      -exit program\n");

    Trim_surface_bbox( data[0], &bb);
    cr = 0.5 * sqrt(SQR(bb.xmax-bb.xmin) + SQR(bb.ymax-bb.ymin) +
            SQR(bb.zmax-bb.zmin));

    view.cs.x = (bb.xmax+bb.xmin)/2.0;
    view.cs.y = (bb.ymax+bb.ymin)/2.0;
    view.cs.z = (bb.zmax+bb.zmin)/2.0;
    view.cop.x = view.cs.x+2*cr;
    view.cop.y = view.cs.y;
    view.cop.z = view.cs.z+cr;
    view.r = cr;
    cop_o.x = view.cop.x - view.cs.x;
    cop_o.y = view.cop.y - view.cs.y;
    cop_o.z = view.cop.z - view.cs.z;
    view.di = 0.0;
    view.da = view.r/2.0;
    view.ox = view.oy = 0.0;

    Trim_default_attrib( &attr );
    Trim_default_visual( &vis );
    vis.mode = _TRIM_DEPTHCUEING;
    vis.pos.teta = 0.0;

    Trim_visual_create( win, &vis, &attr, data, 1, &visid );

    do {
        if( cop_flag ) {
            XSetForeground( disp, gc, color[0] );
            XFillRectangle( disp, win->pixid, gc, win->vxmin, win->vymin,
                    win->width, win->height );

            Trim_visual_do( visid, &view );

            XCopyArea( disp, win->pixid, win->winid, gc, 0, 0,
                    win->width, win->height, 0, 0 );
            XFlush( disp );
        }
        do {
            XNextEvent( disp, &xevent );
        } while( (xevent.type!=KeyPress) );
        switch( XLookupKeysym( &xevent.xkey, 0 ) ) {
        case XK_Escape:
            quit = TRUE;
            break;
        case XK_w:
            vis.mode = _TRIM_WIREFRAME;
            Trim_visual_create( win, &vis, &attr, data, 1, &visid );
            break;
        case XK_d:
            vis.mode = _TRIM_DEPTHCUEING;
            Trim_visual_create( win, &vis, &attr, data, 1, &visid );
            break;
        case XK_h:
            vis.mode = _TRIM_HIDDENLINE;
            Trim_visual_create( win, &vis, &attr, data, 1, &visid );
            break;
        case XK_f:
            vis.mode = _TRIM_FLAT;
            Trim_visual_create( win, &vis, &attr, data, 1, &visid );
            break;
        case XK_g:
            vis.mode = _TRIM_GOURAUD;
            Trim_visual_create( win, &vis, &attr, data, 1, &visid );
            break;
        case XK_p:
            vis.mode = _TRIM_PHONG;
            Trim_visual_create( win, &vis, &attr, data, 1, &visid );
            break;
        case XK_Left:
            cop_flag = new_cop( &view.cop, &view.cs, 4 );
            break;
        case XK_Right:
            cop_flag = new_cop( &view.cop, &view.cs, 2 );
            break;
        case XK_Up:
            cop_flag = new_cop( &view.cop, &view.cs, 1 );
            break;
        case XK_Down:
            cop_flag = new_cop( &view.cop, &view.cs, 3 );
            break;
        case XK_KP_Add:
            cop_flag = TRUE;
            view.da -= view.r/20.0;
            break;
        case XK_KP_Subtract:
            cop_flag = TRUE;
            view.da += view.r/20.0;
            break;
        case XK_KP_Left:
            cop_flag = TRUE;
            view.ox -= view.r/20.0;
            break;
        case XK_KP_Right:
            cop_flag = TRUE;
            view.ox += view.r/20.0;
            break;
        case XK_KP_Up:
            cop_flag = TRUE;
            view.oy += view.r/20.0;
            break;
        case XK_KP_Down:
            cop_flag = TRUE;
            view.oy -= view.r/20.0;
            break;
        default:
            cop_flag = FALSE;
            break;
        }
    } while ( !quit );

    Trim_visual_destroy( visid );
}
