# Image files: the PNG and EXR writers against the old (OpenImageIO) encoding and the film, PNG
# reading against OpenImageIO's, the 8-bit sRGB table against its rule, and the write-beside-and-rename rule.
luz_add_test(test_image
  SOURCES
    image_files.cpp
    test_writers.cpp
    test_encoding.cpp
    test_png_reader.cpp
    test_replacing_file.cpp
  LIBS luz_image PNG::PNG OpenEXR::OpenEXR)
