# Image files: the PNG and EXR writers against the old (OpenImageIO) encoding and the film, PNG
# reading against OpenImageIO's, the 8-bit sRGB table against its rule, the write-beside-and-rename rule, and
# the huge-page memory the image lives in.
luz_add_test(test_image
  SOURCES
    image_files.cpp
    test_writers.cpp
    test_encoding.cpp
    test_png_reader.cpp
    test_replacing_file.cpp
    test_large_memory.cpp
  LIBS luz_image PNG::PNG OpenEXR::OpenEXR)
