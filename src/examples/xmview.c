/* xmview.c */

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
#include "trim/test/xmview.h"

static Trimmed_surface_t *data[1]; /* tessellation data */

static int visid;
static Display *disp;
static TWin_t win;
static GC gc;
static Colormap map;
static unsigned long color[2];

int main( int argc, char **argv )
{
    FILE *f;

    if ( argc!=2 ) {
        printf( "Usage: xmview mfile \n" );
        printf( " mfile .m surface data\n\n" );
        exit( 1 );
    }
    if ( (f=fopen(argv[1], "r" ))==NULL ) {
        fprintf( stderr, "xmview: Cannot open %s\n", argv[1] );
        exit( 1 );
    }
    if ( !read_surface_data(f, &data[0]) ) {
        fprintf( stderr, "xmview: Bad file format %s\n", argv[1] );
        exit( 1 );
    }
    fclose( f );

    init_X( &disp, &map );
    Trim_init( disp, map );

    win.xpos = XW, win.ypos = YW;
    win.vxmin = 0, win.vymin = 0;
    win.width = WW, win.height = HW;
    win.flag = _TRIM_DEFPIX;
    new_window( disp, &win, &gc, map );

    visual_do( disp, &win, gc, data );

    free( data[0]->surface.pt );
    free( data[0]->surface.seg );
    free( data[0]->surface.pol );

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
        fprintf( stderr, "xmview: Cannot open display\n" );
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
    win_h.x = win->xpos, win_h.y = win->ypos;
    win_h.width = win->vxmin+win->width-1, win_h.height = win->vymin+win->height-1;
    win_h.flags = USPosition | PSize;
    att.backing_store=Always;
    win->pixid = _TRIM_NO_ID;
    win->winid = XCreateSimpleWindow( disp, root, win_h.x, win_h.y,
            (unsigned int)win_h.width, (unsigned int)win_h.height, 10,
            color[1], color[0] );
    XChangeWindowAttributes( disp, win->winid, CWBackingStore, &att );
    XSetStandardProperties( disp, win->winid, "xmview", NULL, None, 0, 0, &win_h );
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
Bool new(int v1, int v2, Poledge_t *seg, int nseg)
{
    int i;
    for (i =1; i<=nseg; i++)
        if (seg[i][0]==v1)
            if (seg[i][1]==v2)
                return FALSE;

    return TRUE;
}

static
BOOL read_surface_data( FILE *f, Trimmed_surface_t **data )
{
    point_r3 *ver, *pt;
    Poledge_t *seg;
    Polvert_t *pol;
    int c,n,npt=0,npol=0,nseg=0;
    int i,j,v[3],temp;

    printf("\n We are making Vertex, Edge and Face structure ... \n");
    *data = (Trimmed_surface_t *)malloc( sizeof(Trimmed_surface_t) );
    MEMORY_FAULT( *data==NULL );
    (*data)->surface.pt=pt=(point_r3 *)malloc( (MAXVER+1)*sizeof(point_r3) );
    MEMORY_FAULT( (*data)->surface.pt==NULL );
    (*data)->surface.seg=seg=(Poledge_t *)malloc( (MAXSEG+1)*sizeof(Poledge_t) );
    MEMORY_FAULT( (*data)->surface.seg==NULL );
    (*data)->surface.pol=pol=(Polvert_t *)malloc( (MAXFACE+1)*sizeof(Polvert_t) );
    MEMORY_FAULT( (*data)->surface.pol==NULL );

    REMARK( f );

    while( (c=fgetc(f))== 'V' && !feof(f) ) {
        ungetc( c, f );
        GET_VERTNO( f, n );

        GENERIC_FAULT( n>MAXVER, "xmview: too many vertices" );
        ver = &pt[n];
        GET_VERTEX( f, ver->x, ver->y, ver->z );
        if( n>npt )
            npt = n;
    }
    if( !feof(f) ) ungetc( c, f );
    while( (c=fgetc(f))== 'F' && !feof(f) ) {
        ungetc( c, f );
        GET_FACENO( f, n );
        GENERIC_FAULT( npol==MAXFACE, "xmview: too many faces" );
        npol++;
        GET_FACE( f, pol[npol][0], pol[npol][1], pol[npol][2] );
        pol[npol][3] = 0;

        for (i=0; i<=2; i++)
            v[i]=pol[npol][i];
        /* sort the face verteces */
        for (i=0; i<2; i++)
            for (j=1; j<=2; j++)
                if (v[i]>v[j])
                    {temp=v[i]; v[i]=v[j]; v[j]=temp;}
        /* make the edge structure */
        if (new(v[0],v[1],seg,nseg))
            {nseg=nseg+1;
             seg[nseg][0]=v[0];
             seg[nseg][1]=v[1];
            }
        if (new(v[1],v[2],seg,nseg))
            {nseg=nseg+1;
             seg[nseg][0]=v[1];
             seg[nseg][1]=v[2];
            }
        if (new(v[0],v[2],seg,nseg))
            {nseg=nseg+1;
             seg[nseg][0]=v[0];
             seg[nseg][1]=v[2];
            }
    }
    (*data)->npt = npt;
    (*data)->nseg = nseg;
    (*data)->npol = npol;
    printf("\n Verteces: %d; Edges: %d; Faces: %d. \n",npt,nseg,npol);
    return TRUE;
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
    printf( "      KP4, KP6, KP8, KP2   -object point\n" );
    printf( "      KP+                       -zoom in\n" );
    printf( "      KP-                       -zoom out\n" );
    printf( "      w (Wire Frame)           d (depth cueing)\n" );
    printf( "      h (Hidden Line)         f (Flat Shading)\n" );
    printf( "      g (Gouraud Shading) p (Phong Shading) \n" );
    printf( "      ESC                       -exit program\n" );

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
    vis.mode = _TRIM_PHONG;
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
